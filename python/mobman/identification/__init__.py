"""Identification of the arm's and the base's dynamic parameters from (simulated) measurements."""
