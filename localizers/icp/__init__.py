"""Scan-to-map registration engines behind one interface (see :func:`make_matcher`)."""

from localizers.icp.base import ICPConfig, ICPResult, ScanMatcher, make_matcher

__all__ = ["ICPConfig", "ICPResult", "ScanMatcher", "make_matcher"]
