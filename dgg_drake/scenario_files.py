"""Reading a scenario file: safe YAML 1.2 from a small, regular UTF-8 file, then typed dataclasses
built from it with the field path in every error (`objects[2].size: expected a finite number`).

dgg_drake.scenario defines the Scenario types and what their values mean; this module only reads.
"""

from __future__ import annotations

import dataclasses
import math
import re
import stat
import types
import typing
from pathlib import Path

import yaml

MAX_FILE_BYTES = 1_000_000
"""A scenario file may be at most this large [bytes]."""
MAX_NESTING = 32
"""Mappings and lists may nest at most this deep in a scenario file."""
MAX_VALUES = 100_000
"""A scenario may hold at most this many values (aliases counted each time they are used)."""


class _Yaml12Loader(yaml.SafeLoader):
    """PyYAML's SafeLoader with YAML 1.2's booleans and numbers, and no duplicate keys.

    Only true/false are booleans, so `on: table` is a key; `1e6` and `-2.5E-3` are numbers (YAML 1.1
    wants a dot: `1.0e6`); a lone `.` and a date are strings (YAML 1.2 has no timestamps); a key
    given twice in one mapping is an error (PyYAML keeps the last). A value that an explicit tag
    cannot hold (`!!int x`, `!!timestamp x`, `0b_`) is a ScenarioError naming its line, not
    PyYAML's ValueError or AttributeError.
    """

    def construct_object(self, node, deep=False):
        try:
            return super().construct_object(node, deep=deep)
        except (ScenarioError, RecursionError):
            raise
        except (ValueError, TypeError, AttributeError, OverflowError) as error:
            kind = node.tag.rsplit(":", 1)[-1]
            value = node.value if isinstance(node, yaml.ScalarNode) else f"a {kind}"
            raise ScenarioError(
                f"line {node.start_mark.line + 1}: {quote(value)} is not a valid {kind} "
                f"({shorten(str(error), QUOTE_LIMIT)})"
            ) from None

    def construct_mapping(self, node, deep=False):
        if isinstance(node, yaml.MappingNode):
            seen = {}
            for key_node, _ in node.value:
                key = self.construct_object(key_node, deep=True)
                try:
                    first = seen.get(key)
                except TypeError:  # an unhashable key: let PyYAML report it
                    break
                if first is not None:
                    raise ScenarioError(
                        f"duplicate key {quote(key)} on line {key_node.start_mark.line + 1} "
                        f"(first given on line {first}); each key may appear once in a mapping"
                    )
                seen[key] = key_node.start_mark.line + 1
        return super().construct_mapping(node, deep=deep)


_Yaml12Loader.yaml_implicit_resolvers = {
    first: [
        (tag, regexp)
        for tag, regexp in resolvers
        if tag not in ("tag:yaml.org,2002:bool", "tag:yaml.org,2002:float", "tag:yaml.org,2002:timestamp")
    ]
    for first, resolvers in yaml.SafeLoader.yaml_implicit_resolvers.items()
}
_Yaml12Loader.add_implicit_resolver(
    "tag:yaml.org,2002:bool", re.compile(r"^(?:true|True|TRUE|false|False|FALSE)$"), list("tTfF")
)
_Yaml12Loader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(
        r"""^(?:[-+]?(?:[0-9][0-9_]*\.[0-9_]*|\.[0-9][0-9_]*)(?:[eE][-+]?[0-9]+)?
                  |[-+]?[0-9][0-9_]*[eE][-+]?[0-9]+
                  |[-+]?\.(?:inf|Inf|INF)
                  |\.(?:nan|NaN|NAN))$""",
        re.X,
    ),
    list("-+0123456789."),
)


class ScenarioError(ValueError):
    """A scenario file is missing, malformed or inconsistent; the message names the field path."""


QUOTE_LIMIT = 80
"""Error messages quote at most this many characters of a bad value."""


def quote(value, limit: int = QUOTE_LIMIT) -> str:
    """repr(value), cut to `limit` characters (with "..." and the full length when cut)."""
    text = repr(value)
    return text if len(text) <= limit else f"{text[:limit]}... ({len(text)} characters)"


def read_yaml_tree(*, filename: str | Path | None = None, data: str | None = None):
    """The plain YAML data (dicts, lists, scalars) of a scenario file or text, checked for size and
    nesting; ScenarioError naming the file for anything else (see LoadScenario)."""
    source = "scenario"
    if filename is not None:
        source = str(filename)
        data = _read_scenario_file(Path(filename))
    if not isinstance(data, str):
        raise ScenarioError(f"LoadScenario(data=...) needs the YAML text, got {type(data).__name__}")
    if len(data.encode("utf-8", "surrogatepass")) > MAX_FILE_BYTES:
        raise ScenarioError(f"{source} is larger than {MAX_FILE_BYTES:,} bytes; a scenario is a short text file")
    try:
        tree = yaml.load(data, Loader=_Yaml12Loader)
    except ScenarioError as error:
        raise ScenarioError(f"{source}: {error}") from None
    except yaml.YAMLError as e:
        raise ScenarioError(f"{source} is not valid YAML: " + shorten(" ".join(str(e).split()), 300)) from None
    except RecursionError:
        raise ScenarioError(f"{source} nests mappings or lists too deeply") from None
    if tree is None:
        raise ScenarioError(f"{source} is empty (or holds only comments); a scenario needs at least its objects")
    _check_size(tree, source)
    return tree


def layered(base, overrides):
    """`overrides` laid over `base` (plain YAML data): mappings merge key by key, recursively; any
    other value (a list, a scalar) in `overrides` replaces the one in `base`."""
    if isinstance(base, dict) and isinstance(overrides, dict):
        merged = dict(base)
        for key, value in overrides.items():
            merged[key] = layered(base[key], value) if key in base else value
        return merged
    return overrides


def named_scenario(tree, name: str, source: str):
    """The scenario called `name` in a file that holds several (a mapping from names to scenarios)."""
    if not isinstance(tree, dict) or not all(isinstance(v, dict) for v in tree.values()):
        raise ScenarioError(
            f"{source}: scenario_name {quote(name)} given, but the file is not a mapping of named scenarios"
        )
    if name not in tree:
        names = shorten(", ".join(sorted(str(k) for k in tree)), QUOTE_LIMIT)
        raise ScenarioError(f"{source} holds no scenario named {quote(name)}; it holds: {names}")
    return tree[name]


def _read_scenario_file(path: Path) -> str:
    """The text of a scenario file, refusing what is not a regular, small UTF-8 file."""
    try:
        mode = path.stat().st_mode
    except FileNotFoundError:
        raise ScenarioError(f"scenario file not found: {path}") from None
    except OSError as error:
        raise ScenarioError(f"scenario file {path} cannot be read: {error.strerror}") from None
    if stat.S_ISDIR(mode):
        raise ScenarioError(f"scenario file {path} is a directory; give a .yaml file")
    if stat.S_ISFIFO(mode):
        raise ScenarioError(f"scenario file {path} is a FIFO (a named pipe); give a regular .yaml file")
    if not stat.S_ISREG(mode):
        raise ScenarioError(f"scenario file {path} is not a regular file; give a .yaml file")
    try:
        with open(path, "rb") as stream:
            raw = stream.read(MAX_FILE_BYTES + 1)
    except OSError as error:
        raise ScenarioError(f"scenario file {path} cannot be read: {error.strerror}") from None
    if len(raw) > MAX_FILE_BYTES:
        raise ScenarioError(f"{path} is larger than {MAX_FILE_BYTES:,} bytes; a scenario is a short text file")
    try:
        return raw.decode("utf-8")
    except UnicodeDecodeError as error:
        raise ScenarioError(f"{path} is not UTF-8 text (byte {error.start})") from None


def shorten(text: str, limit: int = QUOTE_LIMIT) -> str:
    """`text` cut to `limit` characters (with "..." when cut)."""
    return text if len(text) <= limit else text[:limit] + "..."


def _check_size(tree, source: str) -> None:
    """ScenarioError if the loaded YAML nests deeper than MAX_NESTING or holds more than MAX_VALUES
    values (aliases make a short file a huge or even cyclic tree)."""
    stack, count = [(tree, 0)], 0
    while stack:
        value, depth = stack.pop()
        count += 1
        if count > MAX_VALUES:
            raise ScenarioError(f"{source} holds more than {MAX_VALUES:,} values (are aliases repeating it?)")
        if depth > MAX_NESTING:
            raise ScenarioError(f"{source} nests mappings or lists more than {MAX_NESTING} deep")
        if isinstance(value, dict):
            stack.extend((v, depth + 1) for pair in value.items() for v in pair)
        elif isinstance(value, list):
            stack.extend((v, depth + 1) for v in value)


# --- typed construction with field paths -------------------------------------------------------


def _join(path: str, key: str) -> str:
    return f"{path}.{key}" if path else key


def _describe(value) -> str:
    if isinstance(value, (dict, list)):
        return type(value).__name__
    if isinstance(value, int) and not isinstance(value, bool) and abs(value) >= 10**30:
        return f"an integer of {len(str(abs(value)))} digits"
    return f"{type(value).__name__} {quote(value)}"


_REQUIRED_KEYS = {"LanguageEvent": ("time", "text")}
"""Keys that have no sensible default: an event without them is a mistake."""


def build_typed(cls, value, path: str):
    """Builds a value of type `cls` from plain YAML data, raising ScenarioError at `path`."""
    origin = typing.get_origin(cls)
    if origin in (typing.Union, types.UnionType):
        args = [a for a in typing.get_args(cls) if a is not type(None)]
        if value is None:
            return None
        return build_typed(args[0], value, path)
    if dataclasses.is_dataclass(cls):
        if not isinstance(value, dict):
            raise ScenarioError(f"{path or 'the scenario'}: expected a mapping, got {_describe(value)}")
        hints = typing.get_type_hints(cls)
        names = [f.name for f in dataclasses.fields(cls)]
        unknown = [k for k in value if k not in names]
        if unknown:
            raise ScenarioError(
                f"unknown key {quote(unknown[0])} in {path or 'the scenario'}; accepted keys: {', '.join(names)}"
            )
        missing = [k for k in _REQUIRED_KEYS.get(cls.__name__, ()) if k not in value]
        if missing:
            raise ScenarioError(f"{path or 'the scenario'}: the key {missing[0]!r} is required")
        kwargs = {k: build_typed(hints[k], v, _join(path, k)) for k, v in value.items()}
        return cls(**kwargs)
    if origin is list:
        (item,) = typing.get_args(cls)
        if not isinstance(value, list):
            raise ScenarioError(f"{path}: expected a list, got {_describe(value)}")
        return [build_typed(item, v, f"{path}[{i}]") for i, v in enumerate(value)]
    if origin is dict:
        key_type, item = typing.get_args(cls)
        if not isinstance(value, dict):
            raise ScenarioError(f"{path}: expected a mapping, got {_describe(value)}")
        return {
            build_typed(key_type, k, path): build_typed(item, v, _join(path, shorten(str(k), QUOTE_LIMIT)))
            for k, v in value.items()
        }
    if cls is float:
        number = _finite_float(value)
        if number is None:
            raise ScenarioError(f"{path}: expected a finite number, got {_describe(value)}")
        return number
    if cls is int:
        if isinstance(value, bool) or not isinstance(value, int):
            raise ScenarioError(f"{path}: expected an integer, got {_describe(value)}")
        if not 0 <= value < 2**32:
            raise ScenarioError(f"{path}: expected an integer in [0, 2**32), got {_describe(value)}")
        return value
    if cls is bool:
        if not isinstance(value, bool):
            raise ScenarioError(f"{path}: expected true or false, got {_describe(value)}")
        return value
    if cls is str:
        if not isinstance(value, str):
            raise ScenarioError(f"{path}: expected a string, got {_describe(value)}")
        return value
    raise TypeError(f"scenario field type {cls} at {path} is not supported")  # a bug, not user input


def _finite_float(value) -> float | None:
    """float(value) for a finite int or float (a 400-digit integer overflows: None), else None."""
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        return None
    try:
        number = float(value)
    except OverflowError:
        return None
    return number if math.isfinite(number) else None
