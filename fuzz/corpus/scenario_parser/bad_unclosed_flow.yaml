system: lps
circle: {radius_m: 1.5
