"""Analyses built on the transport coefficients: Onsager relations (GMD06 Sec. IV) and the
linear stability of the homogeneous cooling state (GMD06 Sec. V)."""
