"""jaxconn: connectivity-aware start/goal selection for constrained motion planning."""

__version__ = "0.1.0"

__all__ = ["FeatureModel", "get_task", "list_tasks", "register_task", "__version__"]


def __getattr__(name):  # lazy imports keep `import jaxconn` cheap
  if name == "FeatureModel":
    from jaxconn.query import FeatureModel
    return FeatureModel
  if name in ("get_task", "list_tasks", "register_task"):
    from jaxconn import tasks
    return getattr(tasks, name)
  raise AttributeError(f"module 'jaxconn' has no attribute {name!r}")
