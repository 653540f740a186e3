# samples: filled in below
