system: lps
---
system: ideal-landing
