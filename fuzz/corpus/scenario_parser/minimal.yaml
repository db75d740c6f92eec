system: lps
