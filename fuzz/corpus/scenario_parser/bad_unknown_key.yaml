system: lps
channel:
  noise: 0.1
