"""A dict as block YAML text for the scenario reader (scenario_from_dict): the reader, not this
module, checks it, so the faults and their texts are those of a file."""
import json
import math
import re

# A string written unquoted reads back as that string (anything else is double-quoted; the reader
# takes a quoted scalar as a string, never as a number or a keyword such as `ground`).
_PLAIN = re.compile(r"[A-Za-z_/.][A-Za-z0-9_ ./+\-]*")
_KEYWORDS = {"true", "false", "yes", "no", "on", "off", "y", "n", "null", "~"}


def _plain(v):
    if hasattr(v, "tolist"):  # numpy arrays and scalars
        return v.tolist()
    if isinstance(v, tuple):
        return list(v)
    return v


def _scalar(v):
    if v is None:
        return "null"
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        if math.isnan(v):
            return ".nan"
        if math.isinf(v):
            return ".inf" if v > 0 else "-.inf"
        return repr(v)
    if isinstance(v, str):
        plain = _PLAIN.fullmatch(v) and not v.endswith(" ") and v.lower() not in _KEYWORDS
        return v if plain else json.dumps(v)
    raise TypeError(f"{type(v).__name__} is not a scenario value")


def _is_scalar(v):
    return not isinstance(v, (dict, list))


def _lines(v, pad, out):
    if isinstance(v, dict):
        for k, item in v.items():
            item = _plain(item)
            key = _scalar(str(k))
            if _is_scalar(item) or not item:
                out.append(f"{pad}{key}: {_inline(item)}")
            elif isinstance(item, list) and all(_is_scalar(_plain(x)) for x in item):
                out.append(f"{pad}{key}: {_inline(item)}")
            else:
                out.append(f"{pad}{key}:")
                _lines(item, pad + "  ", out)
    else:
        for item in v:
            item = _plain(item)
            flat = isinstance(item, list) and all(_is_scalar(_plain(x)) for x in item)
            if _is_scalar(item) or not item or flat:
                out.append(f"{pad}- {_inline(item)}")
                continue
            first = len(out)
            _lines(item, pad + "  ", out)
            out[first] = pad + "- " + out[first][len(pad) + 2:]


def _inline(v):
    v = _plain(v)
    if isinstance(v, dict):
        return "{" + ", ".join(f"{_scalar(str(k))}: {_inline(x)}" for k, x in v.items()) + "}"
    if isinstance(v, list):
        return "[" + ", ".join(_inline(x) for x in v) + "]"
    return _scalar(v)


def dump(d):
    """The dict as block YAML (lists of scalars inline), one key per line."""
    out = []
    _lines(_plain(d), "", out)
    return "\n".join(out) + "\n"
