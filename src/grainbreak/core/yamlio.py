"""Reading the project's YAML files with one-line errors (safe_load: YAML never runs code).

Duplicate keys are refused (plain PyYAML keeps the last one silently, so that two studies, or two
`rhs` of one equation item, of the same name would quietly become one)."""

from __future__ import annotations

from functools import lru_cache

__all__ = ["read_yaml"]


@lru_cache(maxsize=None)
def _loader():
    import yaml

    # libyaml's parser where PyYAML has it (the same documents, several times faster); the
    # constructor is SafeLoader's either way
    base = getattr(yaml, "CSafeLoader", yaml.SafeLoader)

    class UniqueKeyLoader(base):
        def construct_mapping(self, node, deep=False):
            seen = set()
            for key_node, _ in node.value:
                key = self.construct_object(key_node, deep=deep)
                try:
                    dup = key in seen
                except TypeError:  # an unhashable key: let SafeLoader report it
                    break
                if dup:
                    raise yaml.constructor.ConstructorError(
                        None, None, f"duplicate key {key!r} (line {key_node.start_mark.line + 1}; each key once)",
                        key_node.start_mark)
                seen.add(key)
            return super().construct_mapping(node, deep=deep)

    return UniqueKeyLoader


def read_yaml(path, error, label=None):
    """Parse a YAML file; a missing file, bad YAML or a duplicate key raises `error` with one line
    naming the file."""
    import yaml

    name = label or str(path)
    try:
        with open(path) as fh:
            return yaml.load(fh, Loader=_loader())  # a SafeLoader: no Python objects, no code
    except FileNotFoundError:
        raise error(f"{name}: file not found") from None
    except IsADirectoryError:
        raise error(f"{name}: is a directory, not a YAML file") from None
    except yaml.YAMLError as exc:
        raise error(f"{name}: not valid YAML ({' '.join(str(exc).split())})") from None
