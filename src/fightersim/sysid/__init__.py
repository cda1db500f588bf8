"""Parameter estimation from flight data: equation-error least squares and stepwise regression.

* :mod:`.coefficients` -- the measured force and moment coefficients of a record
* :mod:`.noise` -- instrumentation errors on a simulated record (noise, bias, scale, delay)
* :mod:`.compatibility` -- data compatibility: kinematic consistency, instrument biases
* :mod:`.differentiation` -- local-polynomial, Fourier and Wiener smoothing-differentiation
* :mod:`.regressors` -- regressor columns from a record's channels
* :mod:`.least_squares` -- least squares, Cramer-Rao bounds, coloured-residual correction
* :mod:`.stepwise` -- model-structure selection (partial F, predicted square error)
* :mod:`.equation_error` -- the record-level entry points
* :mod:`.output_error` -- output error on the nonlinear longitudinal equations
* :mod:`.frequency_domain` -- frequency-domain equation error, linear state equations

Example::

    fit = fs.sysid.equation_error(th, f16, output="Cm", regressors=["alpha", "q_hat", "elevator_deg"])
    fit.estimates["alpha"], fit.std_errors["alpha"]
    fit.predict(th2)

This package imports no aircraft: the aircraft's constants come in as arguments.
"""

from __future__ import annotations

from .coefficients import COEFFICIENTS, AircraftConstants, measured_coefficient, measured_coefficients
from .compatibility import COMPATIBILITY_PARAMETERS, CompatibilityResult, compatibility_check, reconstruct_kinematics
from .differentiation import DIFFERENTIATION_METHODS, smooth_derivative, smooth_record, wiener_cutoff
from .equation_error import equation_error, measured_output, stepwise_equation_error
from .frequency_domain import (FrequencyDomainFit, LinearFrequencyModel, finite_fourier_transform,
                               frequency_domain_equation_error, frequency_grid, linear_model_frequency_domain)
from .least_squares import (LeastSquaresFit, collinear_columns, colored_residual_covariance, lagged_residual_product,
                            ordinary_least_squares)
from .noise import FLIGHT_TEST_NOISE, corrupt
from .output_error import OUTPUT_ERROR_OUTPUTS, OutputErrorResult, output_error
from .regressors import regressor_column, regressor_matrix, source_channels
from .stepwise import StepwiseResult, predicted_square_error, stepwise_regression

__all__ = [
    "AircraftConstants", "COEFFICIENTS", "measured_coefficient", "measured_coefficients",
    "DIFFERENTIATION_METHODS", "smooth_derivative", "smooth_record", "wiener_cutoff",
    "FLIGHT_TEST_NOISE", "corrupt",
    "COMPATIBILITY_PARAMETERS", "CompatibilityResult", "compatibility_check", "reconstruct_kinematics",
    "equation_error", "measured_output", "stepwise_equation_error",
    "OUTPUT_ERROR_OUTPUTS", "OutputErrorResult", "output_error",
    "FrequencyDomainFit", "LinearFrequencyModel", "finite_fourier_transform", "frequency_grid",
    "frequency_domain_equation_error", "linear_model_frequency_domain",
    "LeastSquaresFit", "ordinary_least_squares", "colored_residual_covariance", "collinear_columns",
    "lagged_residual_product",
    "regressor_column", "regressor_matrix", "source_channels",
    "StepwiseResult", "stepwise_regression", "predicted_square_error",
]
