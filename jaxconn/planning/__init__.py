"""Constrained motion planning: batched CBiRRT over fixed-capacity trees, and the
latent-space planner (the same code steering in a learned chart, ``LatentChart``)."""

from jaxconn.planning.cbirrt import (CBiRRTConfig, ConstrainedFns, LatentChart,
                                     PlanResult, PlanState, Progress, Status,
                                     pair_grid, plan)

__all__ = ["CBiRRTConfig", "ConstrainedFns", "LatentChart", "PlanResult", "PlanState",
           "Progress", "Status", "pair_grid", "plan"]
