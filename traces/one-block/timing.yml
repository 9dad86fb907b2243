# Timing reference, written by `stereo-vp regress --update` (edit tolerances by hand; --update keeps them).
# tolerance: exact | N% (relative to value) | a number (absolute)
fps:                                           {value: 2.168708771, tolerance: "1%"}
latency_ms.min:                                {value: 507.7331955, tolerance: "1%"}
latency_ms.mean:                               {value: 716.2902688, tolerance: "1%"}
latency_ms.max:                                {value: 924.8473421, tolerance: "1%"}
blocks.soc.SGM_GreyCost_0.cycles:              {value: 92224396.38, tolerance: "0.5%"}
blocks.soc.remap_hls_0.cycles:                 {value: 5054355.113, tolerance: "0.5%"}
blocks.soc.remap_hls_1.cycles:                 {value: 5056494.835, tolerance: "0.5%"}
ports.smartconnect/remap_hls_0.read_bytes:     {value: 3686400, tolerance: "exact"}
ports.smartconnect/remap_hls_0.write_bytes:    {value: 614400, tolerance: "exact"}
ports.smartconnect/remap_hls_1.read_bytes:     {value: 3686400, tolerance: "exact"}
ports.smartconnect/remap_hls_1.write_bytes:    {value: 614400, tolerance: "exact"}
ports.smartconnect/SGM_GreyCost_0.read_bytes:  {value: 1228800, tolerance: "exact"}
ports.smartconnect/SGM_GreyCost_0.write_bytes: {value: 614400, tolerance: "exact"}
ports.smartconnect/vga_scanout.read_bytes:     {value: 8886400, tolerance: "exact"}
ports.smartconnect/vga_scanout.write_bytes:    {value: 0, tolerance: "exact"}
ports.ddr/S_AXI_HP0.read_bytes:                {value: 17488000, tolerance: "exact"}
ports.ddr/S_AXI_HP0.write_bytes:               {value: 1843200, tolerance: "exact"}
ports.ddr/PS.read_bytes:                       {value: 0, tolerance: "exact"}
ports.ddr/PS.write_bytes:                      {value: 20889600, tolerance: "exact"}
