,dr.single_efficiency({wait: poll, frames: 2}
