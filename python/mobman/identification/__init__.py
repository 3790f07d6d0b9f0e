"""Identification of the arm's and the base's dynamic parameters from (simulated) measurements.

The seed claims a "full model identification" of the LWA3 and of the RMP400 (§1, §3.2.1) and shows neither
a method nor a result. mobman.identification.arm identifies the arm (docs/identification.md): the base
parameters (QR with column pivoting), an exciting trajectory (Fourier series optimised for the condition
number), measurements of the simulated arm (quantised encoders, noisy torques, zero-phase filtering),
ordinary, weighted and physically consistent (log-Cholesky) least squares with friction and confidence
intervals, held-out validation, and the identified model written back as TOML and URDF; the arm's API is
re-exported here. mobman.identification.base identifies the base (docs/identification.md, "The base").
`mobman run identification --mode arm` runs the arm's pipeline.
"""
from mobman.identification.arm import (ArmIdentification, BaseParameters, Estimate, ExcitationOptions,
                                       FourierTrajectory, Measurement, RankDeficientError, Sensors, Workspace,
                                       base_parameters, check_trajectory, condition_number, consistent_estimate,
                                       excitation, identified_config, identify, least_squares, link_inertials,
                                       measure, optimise_excitation, parameter_errors, parameter_names,
                                       physically_consistent, process, random_states, random_trajectory, sense,
                                       sensors_of, simulate, singular_values, torque_rel_rms, tracking_errors,
                                       weighted_least_squares, write_toml)

__all__ = ["ArmIdentification", "BaseParameters", "Estimate", "ExcitationOptions", "FourierTrajectory", "Measurement",
           "RankDeficientError", "Sensors", "Workspace", "base_parameters", "check_trajectory", "condition_number",
           "consistent_estimate", "excitation", "identified_config", "identify", "least_squares", "link_inertials",
           "measure", "optimise_excitation", "parameter_errors", "parameter_names", "physically_consistent",
           "process", "random_states", "random_trajectory", "sense", "sensors_of", "simulate", "singular_values",
           "torque_rel_rms", "tracking_errors", "weighted_least_squares", "write_toml"]
