"""HDF5 attribute and string-dataset values as plain Python values."""

import math

import numpy as np


def text(value):
    """An HDF5 string (attribute or dataset element) as str, whether stored variable-length or
    fixed-length (bytes)."""
    if isinstance(value, np.ndarray) and value.size == 1:
        value = value.reshape(()).item()
    if isinstance(value, (bytes, np.bytes_)):
        return value.decode("utf-8", "replace").rstrip("\0")
    return str(value)


def number(attrs, name, default=math.nan):
    """A numeric attribute as float; default when absent or not a number."""
    if name not in attrs:
        return default
    try:
        value = np.asarray(attrs[name]).reshape(-1)
        return float(value[0]) if value.size else default
    except (TypeError, ValueError):
        return default


def strings(dataset):
    """A 1-D string dataset as a list of str."""
    return [text(v) for v in np.asarray(dataset[()]).reshape(-1)]
