"""The human model: a 48-DoF floating-base multibody (seed 003 §II-F) built on Pinocchio."""
from exo_estimation.model.human_model import HumanModel, ImuPlacement  # noqa: F401
from exo_estimation.model.body_areas import BODY_AREAS, body_area_of_joint  # noqa: F401
from exo_estimation.model.resolve import DEFAULT_SUBJECT, project_urdf, resolve_urdf  # noqa: F401
