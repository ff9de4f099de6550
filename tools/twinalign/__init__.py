"""twinalign: dynamic misalignment calibration between two INSs (Python tools).

The C core does the calibration; this package holds what surrounds it: the dual-INS
simulator that produces test data, file formats, plots, and (later) the CAN tools.
"""

__version__ = "0.1.0"
