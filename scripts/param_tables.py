#!/usr/bin/env python3
"""Writes the README's parameter tables and the config/*.yaml files from the components' parameter tables.

Each component's parameter table (rfid_core::ParameterTable, in its ROS-free core) is the one place where a
parameter's default, range and meaning are written. Its node prints it with `--print-parameters`; this script
renders that into README.md (between <!-- params:begin --> and <!-- params:end -->) and writes the
component's config/*.yaml (the file users copy and the offline twins read with --config), keeping the file's
leading comment block. Components not moved to a table yet are still rendered from their config file's
comments. Usage: scripts/param_tables.py [--check] [--devel DIR]
(--check: exit 1 if the README or a config file is out of date instead of rewriting it; --devel: the catkin
devel space holding the built nodes, default ./devel).
"""
import os
import re
import subprocess
import sys

import yaml

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
# (package, node, config file relative to ROOT, from_table): from_table components are printed by
# `<node> --print-parameters`; the others are parsed from their config file's comments.
NODES = [
    ("rfid_tag_mapper", "rfid_tag_mapper_node", "src/rfid_tag_mapper/config/tag_mapper.yaml", False),
    ("rfid_trajectory_pf", "rfid_trajectory_pf_node", "src/rfid_trajectory_pf/config/trajectory_pf.yaml", True),
    ("rfid_floor_localizer", "rfid_floor_localizer_node", "src/rfid_floor_localizer/config/floor_localizer.yaml",
     True),
    ("rfid_sensor_model", "inventory_adapter", "src/rfid_sensor_model/config/inventory_adapter.yaml", True),
    ("rfid_sensor_model", "antenna_model_view", "src/rfid_sensor_model/config/antenna_model_view.yaml", True),
    ("rfid_llrp", "llrp_reader", "src/rfid_llrp/config/llrp_reader.yaml", True),
]
KEY = re.compile(r"^(\s*)(#\s*)?([A-Za-z_][A-Za-z0-9_]*):(.*)$")


def split_comment(text):
    """Splits 'value  # comment' outside quotes and brackets."""
    quote = None
    for i, c in enumerate(text):
        if quote:
            if c == quote:
                quote = None
        elif c in "\"'":
            quote = c
        elif c == "#" and (i == 0 or text[i - 1].isspace()):
            return text[:i].strip(), text[i + 1:].strip()
    return text.strip(), ""


def parse_comments(path):
    """Rows (key, default, meaning) from a hand-written config file's comments (components without a table)."""
    rows = []
    stack = []  # (indent, key) of enclosing maps
    block = []  # comment lines right above the next key
    last_was_key = False
    paragraph_block = False  # a comment block above an earlier key of this paragraph describes this one too
    lines = open(path).read().splitlines()
    i = 0
    while i < len(lines):
        line = lines[i]
        i += 1
        stripped = line.strip()
        last = last_was_key
        last_was_key = False
        if not stripped:
            block = []
            paragraph_block = False
            continue
        m = KEY.match(line)
        commented_key = m and m.group(2)
        if stripped.startswith("#") and not (commented_key and m.group(3) == "model"):
            text = stripped.lstrip("#").strip()
            # An indented comment right under a key's inline comment continues it.
            if line[0].isspace() and rows and last and rows[-1][2]:
                last_was_key = True
                rows[-1] = (rows[-1][0], rows[-1][1], rows[-1][2] + " " + text)
                continue
            if not re.match(r"^-+", text):
                block.append(text)
            continue
        if not m:
            continue
        indent = len(m.group(1))
        key = m.group(3)
        value, comment = split_comment(m.group(4))
        # A value spread over several lines ([ ... ]).
        while value.count("[") > value.count("]") and i < len(lines):
            more, more_comment = split_comment(lines[i])
            i += 1
            value += " " + more
            comment = comment or more_comment
        while stack and stack[-1][0] >= indent:
            stack.pop()
        full = ".".join([k for _, k in stack] + [key])
        if value == "":  # a nested map starts
            stack.append((indent, key))
            if comment:
                rows.append((full + ".*", "", comment))
            block = []
            continue
        meaning = comment or " ".join(block)
        if not comment and block:
            paragraph_block = True
        elif not meaning and paragraph_block:
            meaning = "(as above)"
        if commented_key:
            value = "(required)"
        rows.append((full, value, meaning))
        block = []
        last_was_key = True
    return rows


def print_parameters(devel, package, node):
    """The node's table: a list of {name, type, default, range, doc}."""
    exe = os.path.join(devel, "lib", package, node)
    if not os.access(exe, os.X_OK):
        sys.exit(f"param_tables.py: {exe} is not built (scripts/build.sh first); it prints the parameter table")
    out = subprocess.run([exe, "--print-parameters"], check=True, capture_output=True, text=True).stdout
    return yaml.safe_load(out)


def required(entry):
    """Empty-by-default texts (a model, a map file) have no default: the user must give them."""
    return entry["type"] == "text" and entry["default"] == ""


def allowed(entry):
    t, r = entry["type"], entry["range"]
    if t == "bool":
        return "true, false"
    if t == "one of":
        return "one of: " + r
    if r == "":
        return t
    return f"{t}, {r}"


def table_rows(entries):
    rows = []
    for e in entries:
        value = "(required)" if required(e) else e["default"]
        rows.append((e["name"].replace("/", "."), value, f"{e['doc']} ({allowed(e)})"))
    return rows


def leading_comments(path):
    """The config file's leading comment block (kept when the file is rewritten)."""
    if not os.path.exists(path):
        return []
    head = []
    for line in open(path).read().splitlines():
        if line.startswith("#") or line.strip() == "":
            head.append(line)
        else:
            break
    while head and head[-1].strip() == "":
        head.pop()
    return head


def config_text(path, entries):
    """config/*.yaml from the table: every parameter with its default, its meaning and what is allowed."""
    out = leading_comments(path)
    if out:
        out.append("")
    written = set()
    for e in entries:
        parts = e["name"].split("/")
        for depth in range(len(parts) - 1):  # open the enclosing maps the first time they appear
            prefix = "/".join(parts[:depth + 1])
            if prefix not in written:
                written.add(prefix)
                out.append("  " * depth + parts[depth] + ":")
        indent = "  " * (len(parts) - 1)
        comment = f"# {e['doc']} ({allowed(e)})"
        if required(e):
            out.append(f"{indent}# {parts[-1]}:   {comment}; required, no default")
            continue
        value = e["default"]
        if e["type"] in ("text", "one of") and (value == "" or not re.match(r"^[A-Za-z0-9_./:~-]+$", value)):
            value = "'" + value.replace("'", "''") + "'"
        out.append(f"{indent}{parts[-1]}: {value}   {comment}")
    return "\n".join(out) + "\n"


def render(devel, configs):
    out = ["<!-- params:begin -->",
           "<!-- generated by scripts/param_tables.py from each component's parameter table (its node's "
           "--print-parameters) or, where there is none yet, its config/*.yaml; edit those -->"]
    for package, node, rel, from_table in NODES:
        path = os.path.join(ROOT, rel)
        if from_table:
            entries = print_parameters(devel, package, node)
            configs[path] = config_text(path, entries)
            rows = table_rows(entries)
            source = f"the parameter table; the file [`{rel}`]({rel}) is generated from it"
        else:
            if not os.path.exists(path):
                continue
            rows = parse_comments(path)
            source = f"[`{rel}`]({rel})"
        out.append("")
        out.append(f"**`{node}`** (private parameters; defaults from {source})")
        out.append("")
        out.append("| parameter | default | meaning |")
        out.append("|---|---|---|")
        for key, value, meaning in rows:
            cell = value.replace("|", "\\|")
            text = meaning.replace("|", "\\|")
            out.append(f"| `{key}` | `{cell}` | {text} |" if value else f"| `{key}` | | {text} |")
    out.append("<!-- params:end -->")
    return "\n".join(out)


def main():
    devel = os.path.join(ROOT, "devel")
    if "--devel" in sys.argv:
        devel = sys.argv[sys.argv.index("--devel") + 1]
    readme_path = os.path.join(ROOT, "README.md")
    readme = open(readme_path).read()
    begin, end = readme.find("<!-- params:begin -->"), readme.find("<!-- params:end -->")
    if begin < 0 or end < 0:
        sys.exit("param_tables.py: README.md has no <!-- params:begin --> ... <!-- params:end --> markers")
    configs = {}
    new = readme[:begin] + render(devel, configs) + readme[end + len("<!-- params:end -->"):]
    stale = [p for p, text in configs.items() if not os.path.exists(p) or open(p).read() != text]
    if "--check" in sys.argv:
        if new != readme:
            stale.append(readme_path)
        if stale:
            sys.exit("param_tables.py: out of date: " + ", ".join(os.path.relpath(p, ROOT) for p in stale) +
                     "; run scripts/param_tables.py")
        return
    open(readme_path, "w").write(new)
    for p, text in configs.items():
        open(p, "w").write(text)


if __name__ == "__main__":
    main()
