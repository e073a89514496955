from typing import Any, Optional, Union

import numpy as np
import numpy.typing as npt

Number = Union[float, int, str]
ArrayLike = npt.ArrayLike
FloatArray = npt.NDArray[np.float64]

class ConvergenceError(RuntimeError): ...

class Hertz:
    contact_radius: float
    """m"""
    max_pressure: float
    """Pa"""
    approach: float
    """m"""
    def to_dict(self) -> dict[str, float]: ...

class Profile:
    r: FloatArray
    pressure: FloatArray
    separation: Optional[FloatArray]
    bulk_deformation: Optional[FloatArray]
    microcontact_radius: Optional[FloatArray]
    microcontact_density: Optional[FloatArray]
    microhardness: Optional[FloatArray]
    real_area_ratio: Optional[FloatArray]
    def to_dict(self) -> dict[str, FloatArray]: ...

class Result:
    model: str
    asperity_model: Optional[str]
    max_pressure: float
    macrocontact_radius: float
    approach: Optional[float]
    load: float
    alpha: float
    tau: float
    hertz: Hertz
    max_pressure_ratio: float
    macrocontact_radius_ratio: float
    real_contact_area: Optional[float]
    microcontact_count: Optional[float]
    iterations: Optional[int]
    residual: Optional[float]
    load_error: Optional[float]
    gamma: Optional[float]
    critical_load: Optional[float]
    critical_load_eq29: Optional[float]
    regime: Optional[str]
    greenwood_tripp_mu: Optional[float]
    notes: list[str]
    warnings: list[str]
    profile: Profile
    def to_dict(self) -> dict[str, Any]: ...

class Thermal:
    micro_resistance: float
    macro_resistance: float
    joint_resistance: float
    conductivity: float
    macrocontact_radius: float
    body_radius: Optional[float]
    conductance_area: float
    joint_conductance: float
    micro_conductance: float
    macro_conductance: float
    model: str
    mechanics: Result
    def to_dict(self) -> dict[str, Any]: ...

def hertz(**case: Number) -> tuple[Hertz, Optional[float], float]: ...
def solve(
    model: str = "full",
    asperity_model: str = "plastic",
    radius_correlation: str = "eq26",
    correlation: str = "paper",
    grid_points: Optional[int] = None,
    max_iterations: Optional[int] = None,
    tolerance: Optional[float] = None,
    **case: Number,
) -> Result: ...
def thermal(
    model: str = "full",
    conductance_law: str = "correlation",
    radius_correlation: str = "eq26",
    correlation: str = "paper",
    **case: Number,
) -> Thermal: ...
def sweep(alpha: ArrayLike, tau: ArrayLike, modulus_to_hardness: ArrayLike) -> dict[str, Any]: ...
def max_pressure_ratio(alpha: ArrayLike, tau: ArrayLike) -> Union[float, FloatArray]: ...
def macrocontact_radius_ratio(alpha: ArrayLike, tau: ArrayLike, correlation: str = "eq26") -> Union[float, FloatArray]: ...
def improved_max_pressure_ratio(alpha: ArrayLike, hardness_to_hertz_pressure: ArrayLike) -> Union[float, FloatArray]: ...
def improved_macrocontact_radius_ratio(alpha: ArrayLike, hardness_to_hertz_pressure: ArrayLike) -> Union[float, FloatArray]: ...
