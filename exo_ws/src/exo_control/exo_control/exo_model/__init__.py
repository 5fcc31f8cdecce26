"""The exoskeleton model interface (docs/models/exo-interface.md): a human state in, support
wrenches on named links with covariance, the device's weight and its balancing reactions out;
the registry of the devices by name."""
from .balance import Anchor
from .base import ExoModel
from .loads import DeviceWeight, ExoLoads, SupportWrench
from .registry import create_exo_model, default_params, exo_model_class, exo_model_names, params_for
from .state import HumanKinematics, HumanState

__all__ = ["Anchor", "DeviceWeight", "ExoLoads", "ExoModel", "HumanKinematics", "HumanState", "SupportWrench",
           "create_exo_model", "default_params", "exo_model_class", "exo_model_names", "params_for"]
