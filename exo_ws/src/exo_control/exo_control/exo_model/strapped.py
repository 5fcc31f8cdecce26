"""What the upper-arm devices whose frame is strapped to the trunk share (PAM, cam): the
parameters of the frame (arm `sides`, `anchor_links` / `anchor_points` / `anchor_shares`, the
device's centre of mass `com_link` / `com_point`) and the links the model loads and reads.

A device's parameters dataclass declares these fields with its own defaults and calls
`check_strapped_frame` at the end of its `__post_init__`; its model derives from
`StrappedArmModel`, whose `_setup` builds `params.design()` and the anchors."""
from __future__ import annotations

from ..errors import ExoParameterError
from .arm import UPPER_ARM
from .balance import Anchor, check_anchors
from .base import ExoModel
from .params import points3, sides, vec3


def strapped_anchors(p) -> tuple:
    """The validated anchors of the parameters `p` (its anchor_links, anchor_points, anchor_shares)."""
    return check_anchors(tuple(Anchor(link, point, share) for link, point, share in
                               zip(p.anchor_links, p.anchor_points, p.anchor_shares)), "anchor_links")


def check_strapped_frame(p) -> None:
    """Normalize the frame fields of the frozen parameters dataclass `p` in place and check them
    (ExoParameterError naming the field)."""
    set_ = object.__setattr__
    set_(p, "sides", sides("sides", p.sides))
    set_(p, "com_point", vec3("com_point", p.com_point))
    set_(p, "anchor_links", tuple(p.anchor_links))
    set_(p, "anchor_points", points3("anchor_points", p.anchor_points))
    set_(p, "anchor_shares", tuple(float(s) for s in p.anchor_shares))
    if not (len(p.anchor_links) == len(p.anchor_points) == len(p.anchor_shares)):
        raise ExoParameterError("anchor_links", "anchor_links, anchor_points, anchor_shares differ in length")
    strapped_anchors(p)


class StrappedArmModel(ExoModel):
    """An ExoModel loading the upper arms of `params.sides`, its reactions on the anchors."""

    def _setup(self) -> None:
        self.design = self.params.design()
        self.anchors = strapped_anchors(self.params)

    @property
    def links(self) -> tuple:
        return tuple(UPPER_ARM[s] for s in self.params.sides) + tuple(a.link for a in self.anchors)

    def kinematic_links(self) -> tuple:
        return tuple(dict.fromkeys(self.links + (self.params.com_link,)))
