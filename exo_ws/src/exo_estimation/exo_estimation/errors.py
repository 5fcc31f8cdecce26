"""Domain errors of exo_estimation. Each message names the offending field, key, line or link."""


class ExoEstimationError(Exception):
    """Base class of the package's errors."""


class ModelError(ExoEstimationError):
    """A URDF that cannot be used as a human model (missing link/joint/sensor, bad values)."""


class UnknownNameError(ModelError, KeyError):
    """A joint, link or sensor name that the model does not have."""

    def __str__(self) -> str:  # KeyError quotes its argument; keep the message readable
        return str(self.args[0]) if self.args else ""


class MeasurementError(ExoEstimationError):
    """A measurement that cannot be used: NaN/Inf, wrong size, unknown name. `field` names it."""

    def __init__(self, field: str, message: str):
        super().__init__(f"{field}: {message}")
        self.field = field


class NotIdentifiable(ExoEstimationError):
    """The requested estimate is not determined by the measurements (e.g. two unknown wrenches)."""


class ParseError(ExoEstimationError):
    """Bytes or text of a sensor stream/file that do not follow the format."""


class CaseFormatError(ExoEstimationError):
    """An estimator case/result file with a missing or malformed key (`key` names it)."""

    def __init__(self, key: str, message: str):
        super().__init__(f"{key}: {message}")
        self.key = key
