"""Constrained motion planning: batched CBiRRT over fixed-capacity trees."""

from jaxconn.planning.cbirrt import (CBiRRTConfig, ConstrainedFns, PlanResult,
                                     PlanState, Progress, Status, pair_grid,
                                     plan)

__all__ = ["CBiRRTConfig", "ConstrainedFns", "PlanResult", "PlanState",
           "Progress", "Status", "pair_grid", "plan"]
