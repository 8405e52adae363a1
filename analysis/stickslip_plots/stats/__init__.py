"""Pure functions on the records of read/: arrays and numbers in, arrays and numbers out."""
