"""How a config argument becomes YAML text for the C++ readers."""

import os
from collections.abc import Mapping


def merge(base, over):
    """`over` merged into a copy of `base`, mapping by mapping."""
    out = dict(base)
    for key, value in over.items():
        if isinstance(value, Mapping) and isinstance(out.get(key), Mapping):
            out[key] = merge(out[key], value)
        else:
            out[key] = value
    return out


def config_text(config, overrides):
    """(yaml_text, source, overrides) for `config`: None, a YAML file path, YAML text, or a
    mapping of settings; keyword `overrides` are merged over it."""
    if config is None:
        return "", "<python>", dict(overrides)
    if isinstance(config, Mapping):
        return "", "<python>", merge(config, overrides)
    if isinstance(config, os.PathLike) or (
        isinstance(config, str) and "\n" not in config and config.endswith((".yaml", ".yml"))
    ):
        path = os.fspath(config)
        with open(path, encoding="utf-8") as f:
            return f.read(), path, dict(overrides)
    if isinstance(config, str):
        return config, "<yaml>", dict(overrides)
    raise TypeError(
        "config: expected None, a YAML file path, YAML text or a dict, got "
        + type(config).__name__
    )
