# Timing reference, written by `stereo-vp regress --update` (edit tolerances by hand; --update keeps them).
# tolerance: exact | N% (relative to value) | a number (absolute)
fps:                                           {value: 22.4265235, tolerance: "1%"}
latency_ms.min:                                {value: 45.22666871, tolerance: "1%"}
latency_ms.mean:                               {value: 53.58486204, tolerance: "1%"}
latency_ms.max:                                {value: 61.94305537, tolerance: "1%"}
blocks.soc.SGM_GreyCost_0.cycles:              {value: 8585467.371, tolerance: "0.5%"}
blocks.soc.SGM_GreyCost_1.cycles:              {value: 8916481.409, tolerance: "0.5%"}
blocks.soc.SGM_GreyCost_2.cycles:              {value: 8916875.604, tolerance: "0.5%"}
blocks.soc.SGM_GreyCost_3.cycles:              {value: 8917052.354, tolerance: "0.5%"}
blocks.soc.SGM_GreyCost_4.cycles:              {value: 8586376.4, tolerance: "0.5%"}
ports.smartconnect/SGM_GreyCost_0.read_bytes:  {value: 140400, tolerance: "exact"}
ports.smartconnect/SGM_GreyCost_0.write_bytes: {value: 67500, tolerance: "exact"}
ports.smartconnect/SGM_GreyCost_1.read_bytes:  {value: 145800, tolerance: "exact"}
ports.smartconnect/SGM_GreyCost_1.write_bytes: {value: 67500, tolerance: "exact"}
ports.smartconnect/SGM_GreyCost_2.read_bytes:  {value: 145800, tolerance: "exact"}
ports.smartconnect/SGM_GreyCost_2.write_bytes: {value: 67500, tolerance: "exact"}
ports.smartconnect/SGM_GreyCost_3.read_bytes:  {value: 145800, tolerance: "exact"}
ports.smartconnect/SGM_GreyCost_3.write_bytes: {value: 67500, tolerance: "exact"}
ports.smartconnect/SGM_GreyCost_4.read_bytes:  {value: 140400, tolerance: "exact"}
ports.smartconnect/SGM_GreyCost_4.write_bytes: {value: 67500, tolerance: "exact"}
ports.smartconnect/vga_scanout.read_bytes:     {value: 1443200, tolerance: "exact"}
ports.smartconnect/vga_scanout.write_bytes:    {value: 0, tolerance: "exact"}
ports.ddr/S_AXI_HP0.read_bytes:                {value: 2161400, tolerance: "exact"}
ports.ddr/S_AXI_HP0.write_bytes:               {value: 337500, tolerance: "exact"}
ports.ddr/PS.read_bytes:                       {value: 0, tolerance: "exact"}
ports.ddr/PS.write_bytes:                      {value: 1350000, tolerance: "exact"}
