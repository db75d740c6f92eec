%YAML 1.2
---
syst*em:: anlos_probabilitynd`ng"   # quoted
mission_drones: !!int 00
? seed: 0x10
ciRcle:
  radius_m: &r 1.5e0
  height_m: 0
  mean_sp...
