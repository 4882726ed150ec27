"""Reading the project's YAML files with one-line errors (safe_load: YAML never runs code)."""

from __future__ import annotations


def read_yaml(path, error=ValueError, label=None):
    """Parse a YAML file; a missing file or bad YAML raises `error` with one line naming it."""
    import yaml

    name = label or str(path)
    try:
        with open(path) as fh:
            return yaml.safe_load(fh)
    except FileNotFoundError:
        raise error(f"{name}: file not found") from None
    except yaml.YAMLError as exc:
        raise error(f"{name}: not valid YAML ({str(exc).splitlines()[0]})") from None
