"""Type stubs of seal_flutter (see the module docstring for units and sections)."""

import os
from typing import Any, Dict, List, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

MODELS: Tuple[str, ...]

ArrayLike = Union[float, int, npt.ArrayLike]

def flow(pi_t: ArrayLike, gamma: float = 1.4, area_ratio: float = 1.0) -> Dict[str, Any]: ...
def point(
    omega: ArrayLike,
    st: ArrayLike,
    eh: ArrayLike,
    h_prime: ArrayLike,
    gamma: ArrayLike = 1.4,
    model: str = "ho",
    swirl_mach: ArrayLike = 0.0,
    out: Optional[Tuple[npt.NDArray[np.float64], ...]] = None,
    outputs: Sequence[str] = ("p_hat_c", "p_hat_s", "w_tilde"),
) -> Dict[str, Union[float, npt.NDArray[np.float64], None]]: ...
def critical(
    eh: float,
    h_prime: float,
    omega: Optional[float] = None,
    k: Optional[float] = None,
    gamma: float = 1.4,
    model: str = "ho",
) -> List[float]: ...
def critical_zero_nd(omega: float, h_prime: float, gamma: float = 1.4, model: str = "ho") -> float: ...
def run(
    case: Union[str, os.PathLike[str], Dict[str, Any], None] = None,
    samples: Optional[int] = None,
    seed: int = 0,
) -> Dict[str, Any]: ...
def map(
    h_prime: float,
    eh_range: Tuple[float, float] = (-2.0, 1.0),
    st_range: Tuple[float, float] = (0.1, 10.0),
    n: int = 200,
    omega: Optional[float] = None,
    k: Optional[float] = None,
    gamma: float = 1.4,
    model: str = "ho",
) -> npt.NDArray[np.float64]: ...
def effective_gaps(
    clearances: ArrayLike,
    tip_widths: ArrayLike,
    pitch: float,
    model: str = "laby3",
    cd: Optional[ArrayLike] = None,
    carry_over: str = "vermes",
) -> Dict[str, npt.NDArray[np.float64]]: ...

class ModelRangeWarning(UserWarning): ...

def calibrate(
    case: Union[str, "os.PathLike[str]", Dict[str, Any], None],
    data: Union[str, "os.PathLike[str]", Dict[str, Any]],
    fit: Optional[str] = ...,
    carry_over: Optional[str] = ...,
    samples: Optional[int] = ...,
    seed: int = ...,
) -> Dict[str, Any]: ...
