system: lps
? {seed: 1}
: 2
