"""The one config system of the suite: frozen, strict pydantic models, loaded from YAML.

Every component config (front ends, back ends, ICP engines, protocols, simulator knobs,
benchmark matrices) subclasses :class:`StrictConfig`:

- unknown keys are errors that name the key (``extra="forbid"``);
- values are never coerced: an ``int`` field refuses ``2.5`` and ``True``, a ``float``
  field refuses ``True`` and ``"1"``, a ``bool`` field refuses ``1`` (``strict=True``);
- choices are ``Literal`` values or enums; bounds are ``Field(gt=..., lt=...)``;
- every number is finite: NaN and infinities are refused (``allow_inf_nan=False``);
- instances are immutable (``frozen=True``), so a config can be part of a cache key.

Fixed-length numeric vectors (sigmas, perturbations) are tuples; YAML gives lists, so the
:data:`Float2`, :data:`Float3`, :data:`NonNeg3`, :data:`Pos3` ... aliases accept a list of
the right length (and nothing else), with per-element bounds where named. :func:`format_validation_error` turns a pydantic error into lines that
name the file, the key path and the allowed values.
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Any, TypeVar

import yaml
from pydantic import BaseModel, BeforeValidator, ConfigDict, Field, Strict, ValidationError


#: What a name that becomes a folder or file name (a run, dataset, environment or split) may be: a
#: single path component, never hidden, never ``.`` or ``..``, at most 100 characters.
NAME_PATTERN = r"^[A-Za-z0-9][A-Za-z0-9._-]*$"


def check_name(name: Any, what: str = "name") -> str:
    """``name`` if it is a plain folder name (:data:`NAME_PATTERN`), else ``ValueError`` naming
    ``what``: the one check every name that becomes a path goes through."""
    import re

    if not isinstance(name, str) or not re.fullmatch(NAME_PATTERN, name) or len(name) > 100:
        raise ValueError(f"{what}: {name!r} is not a plain folder name (letters, digits, '.', '_', '-'; "
                         "not starting with a dot)")
    return name


def _list_to_tuple(v: Any) -> Any:
    return tuple(v) if isinstance(v, list) else v


_NonNeg = Annotated[float, Field(ge=0)]
_Pos = Annotated[float, Field(gt=0)]
Float2 = Annotated[tuple[float, float], BeforeValidator(_list_to_tuple)]
Float3 = Annotated[tuple[float, float, float], BeforeValidator(_list_to_tuple)]
NonNeg2 = Annotated[tuple[_NonNeg, _NonNeg], BeforeValidator(_list_to_tuple)]
NonNeg3 = Annotated[tuple[_NonNeg, _NonNeg, _NonNeg], BeforeValidator(_list_to_tuple)]
NonNeg5 = Annotated[tuple[_NonNeg, _NonNeg, _NonNeg, _NonNeg, _NonNeg], BeforeValidator(_list_to_tuple)]
Pos2 = Annotated[tuple[_Pos, _Pos], BeforeValidator(_list_to_tuple)]
Pos3 = Annotated[tuple[_Pos, _Pos, _Pos], BeforeValidator(_list_to_tuple)]
FloatList = Annotated[tuple[float, ...], BeforeValidator(_list_to_tuple)]
NonNegList = Annotated[tuple[_NonNeg, ...], BeforeValidator(_list_to_tuple)]
IntList = Annotated[tuple[int, ...], BeforeValidator(_list_to_tuple)]


class _PathMarker:
    """Marks a string field as a file path (relative paths resolve against the config's folder)."""

    def __repr__(self) -> str:
        return "PathMarker"


PATH = _PathMarker()
PathStr = Annotated[str, PATH]


def is_path_field(model: type[BaseModel], name: str) -> bool:
    """Whether field ``name`` of ``model`` is a :data:`PathStr` (optionally ``| None``)."""
    import typing

    f = model.model_fields.get(name)
    if f is None:
        return False
    if any(m is PATH for m in f.metadata):
        return True
    todo = [f.annotation]
    while todo:
        t = todo.pop()
        if typing.get_origin(t) is Annotated and any(m is PATH for m in t.__metadata__):
            return True
        todo += list(typing.get_args(t))
    return False


def tuple_of(item: Any) -> Any:
    """A variable-length tuple field of ``item`` that accepts a YAML list."""
    return Annotated[tuple[item, ...], BeforeValidator(_list_to_tuple)]


def choice(enum_cls: type) -> Any:
    """An enum field that accepts the enum's values from YAML (strict mode wants instances)."""
    return Annotated[enum_cls, Strict(False)]


class StrictConfig(BaseModel):
    """Base of every typed config in the suite (see the module docstring)."""

    model_config = ConfigDict(extra="forbid", frozen=True, strict=True, allow_inf_nan=False)  # every number finite

    def selected_code(self) -> tuple[str, ...]:
        """Modules this config selects by name at run time (an engine chosen by a string), which no
        import statement names: a cache key digests them beside the importing code. Default: none."""
        return ()


def selected_code(cfg: Any) -> tuple[str, ...]:
    """Every module selected by ``cfg`` and the configs nested in it (fields, lists, dicts), sorted."""
    found: set[str] = set()
    todo = [cfg]
    while todo:
        x = todo.pop()
        if isinstance(x, StrictConfig):
            found.update(x.selected_code())
            todo.extend(getattr(x, name) for name in type(x).model_fields)
        elif isinstance(x, (list, tuple)):
            todo.extend(x)
        elif isinstance(x, dict):
            todo.extend(x.values())
    return tuple(sorted(found))


def deep_merge(base: dict[str, Any], over: dict[str, Any]) -> dict[str, Any]:
    """``base`` with ``over`` on top; nested mappings merge key by key."""
    out = dict(base)
    for k, v in over.items():
        out[k] = deep_merge(out[k], v) if isinstance(v, dict) and isinstance(out.get(k), dict) else v
    return out


def set_nested(d: dict[str, Any], dotted: str, value: Any) -> dict[str, Any]:
    """``d`` with ``a.b.c = value`` (sweeps and overrides may name nested fields, e.g. ``icp.engine``)."""
    head, _, rest = dotted.partition(".")
    out = dict(d)
    out[head] = set_nested(dict(out.get(head) or {}), rest, value) if rest else value
    return out


def from_dotted(items: dict[str, Any]) -> dict[str, Any]:
    """Nested params from dotted keys (``{"loops.every": 3}`` -> ``{"loops": {"every": 3}}``), as a
    script's ``--set loops.every=3`` gives them."""
    out: dict[str, Any] = {}
    for k, v in items.items():
        out = set_nested(out, k, v)
    return out


C = TypeVar("C", bound=BaseModel)


def _model_at(model: type[BaseModel] | None, loc: tuple) -> type[BaseModel] | None:
    """The (nested) model class that owns the key at ``loc`` (list/dict indexes are skipped)."""
    import typing

    for part in loc:
        if model is None:
            return None
        f = model.model_fields.get(str(part)) if isinstance(part, str) else None
        if f is None:
            continue  # an index into a list or dict: stay on the same model
        todo, found = [f.annotation], None
        while todo and found is None:
            t = todo.pop()
            if isinstance(t, type) and issubclass(t, BaseModel):
                found = t
            else:
                todo += list(typing.get_args(t))
        model = found
    return model


def format_validation_error(src: str, err: ValidationError, title: str = "invalid config",
                            model: type[BaseModel] | None = None, prefix: str = "") -> str:
    """One line per problem: ``<src>: <title>`` then ``  key.path: what is wrong`` (with the allowed
    values for choices and the allowed keys for an unknown key, where ``model`` is given)."""
    lines = [f"{src}: {title}"]
    for e in err.errors():
        parts = [str(x) for x in e["loc"] if not (isinstance(x, str) and "[" in x and x.endswith("]"))]
        loc = ".".join(([prefix] if prefix else []) + parts) or "<top>"
        msg = e["msg"]
        if e["type"] == "extra_forbidden":
            owner = _model_at(model, tuple(e["loc"][:-1])) if model is not None else None
            allowed = f" for {owner.__name__}; allowed: {sorted(owner.model_fields)}" if owner is not None else ""
            lines.append(f"  {loc}: unknown key{allowed}")
        elif e["type"] == "missing":
            lines.append(f"  {loc}: required")
        elif e["type"] == "value_error":
            msg = msg.removeprefix("Value error, ")
            key, sep, rest = msg.partition(": ")
            if sep and key and " " not in key and loc != "<top>":  # the validator named a key below loc
                lines.append(f"  {loc}.{key}: {rest}")
            else:
                lines.append(f"  {loc}: {msg}")
        elif e["type"] in ("literal_error", "enum"):
            allowed = str((e.get("ctx") or {}).get("expected", "")).replace(" or ", ", ")
            lines.append(f"  {loc}: {e.get('input')!r} is not allowed; allowed: [{allowed}]")
        elif e["type"] == "union_tag_invalid":
            ctx = e.get("ctx") or {}
            lines.append(f"  {loc}: {ctx.get('tag')!r} is not allowed; allowed: [{ctx.get('expected_tags')}]")
        else:
            lines.append(f"  {loc}: {msg} (got {e.get('input')!r})")
    return "\n".join(lines)


def validate_config(cls: type[C], doc: Any, src: str) -> C:
    """``cls.model_validate(doc)`` with errors as :class:`ValueError` naming ``src`` and the keys."""
    if isinstance(doc, cls):
        return doc
    if doc is None:
        doc = {}
    if not isinstance(doc, dict):
        raise ValueError(f"{src}: expected a mapping of {cls.__name__} fields, got {type(doc).__name__}")
    try:
        return cls.model_validate(doc)
    except ValidationError as e:
        raise ValueError(format_validation_error(src, e, f"invalid {cls.__name__}", cls)) from None


def load_yaml(path: str | Path) -> Any:
    """A YAML document (safe loader); errors name the file."""
    p = Path(path)
    try:
        return yaml.safe_load(p.read_text())
    except FileNotFoundError:
        raise ValueError(f"{p}: no such file") from None
    except yaml.YAMLError as e:
        raise ValueError(f"{p}: not valid YAML: {e}") from None
