system: automatic-landing
base: &b {slot_us: 3000}
tdma: *b
