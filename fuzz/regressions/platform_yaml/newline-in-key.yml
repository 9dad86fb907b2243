smartconnect:
  "latency\ncycles": 12
