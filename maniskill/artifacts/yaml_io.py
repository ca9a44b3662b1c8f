"""Deterministic YAML: the same data always gives the same bytes.

Keys keep the order the data was built in (artifacts build theirs in a fixed
order), no anchors or aliases, block style, UTF-8, no line wrapping.
"""

from typing import Any

import yaml

_Dumper: type[yaml.SafeDumper] = getattr(yaml, "CSafeDumper", yaml.SafeDumper)


class _NoAliasDumper(_Dumper):  # type: ignore[misc, valid-type]
    def ignore_aliases(self, data: Any) -> bool:
        return True


def dump_yaml(data: Any) -> str:
    """`data` as deterministic block-style YAML text."""
    return yaml.dump(
        data,
        Dumper=_NoAliasDumper,
        sort_keys=False,
        allow_unicode=True,
        default_flow_style=False,
        width=10_000,
    )


def load_yaml(text: str) -> Any:
    """Parses YAML text safely (no Python objects).

    Raises:
        yaml.YAMLError: the text is not YAML.
    """
    loader: type[yaml.SafeLoader] = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
    return yaml.load(text, Loader=loader)
