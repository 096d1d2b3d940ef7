"""Encoder and head, multi-scale InfoNCE, null-space augmentation."""

from jaxconn.nn.augment import null_space_augment
from jaxconn.nn.losses import multiscale_info_nce, scale_weights
from jaxconn.nn.models import ConnectivityModel, init_variables, num_params

__all__ = ["ConnectivityModel", "init_variables", "multiscale_info_nce",
           "null_space_augment", "num_params", "scale_weights"]
