"""Reading a stickslip HDF5 file into plain records; nothing here computes physics."""
