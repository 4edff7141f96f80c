"""Reading the hand-written JSON descriptions of hw/ (register maps, the PL's deployment): one error type and one
loader, so every tool reports a bad file the same way (path, what is wrong) instead of a Python traceback."""

import json


class DescError(Exception):
    pass


def load_object(path, known_keys, required_keys=()):
    """The JSON object in `path`; DescError for an unreadable file, invalid JSON, a non-object, an unknown
    top-level key or a missing required one."""
    try:
        with open(path, encoding="utf-8") as f:
            raw = json.load(f)
    except OSError as e:
        raise DescError(f"{path}: cannot read: {e.strerror}")
    except json.JSONDecodeError as e:
        raise DescError(f"{path}: not valid JSON: {e}")
    except UnicodeDecodeError as e:
        raise DescError(f"{path}: not UTF-8 text: byte 0x{e.object[e.start]:02x} at offset {e.start}")
    except RecursionError:
        raise DescError(f"{path}: nested too deeply")
    if not isinstance(raw, dict):
        raise DescError(f"{path}: the description must be a JSON object")
    for k in raw:
        if k not in known_keys:
            raise DescError(f"{path}: unknown key '{k}' (known: {', '.join(sorted(known_keys))})")
    for k in required_keys:
        if k not in raw:
            raise DescError(f"{path}: missing key '{k}'")
    return raw


def parse_int(value, where):
    """A JSON number or a "0x..." / decimal string as an int; DescError naming `where` otherwise (booleans too)."""
    if isinstance(value, bool):
        raise DescError(f"{where}: expected a number, got {value!r}")
    if isinstance(value, int):
        return value
    if isinstance(value, str):
        try:
            return int(value, 0)
        except ValueError:
            pass
    raise DescError(f"{where}: expected a number or a '0x...' string, got {value!r}")
