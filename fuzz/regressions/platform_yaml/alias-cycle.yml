sgm: &s {blocks: 5, a: *s}
