"""Generates the CLI reference (`reference/cli.md`, not committed) before each build from
the same definitions as the tool: each command's `--help` (clap, from the flags' and the
parameter table's definitions) and, for the commands that take a case, the parameter
table itself (`roughcontact._roughcontact._params`: the key's CLI flag, TOML key, Python
keyword, kind, help and choices), so the reference cannot disagree with the tool.
"""

import os
import re
import subprocess
from pathlib import Path

CASE_COMMANDS = ["hertz", "solve", "thermal", "compare", "sweep", "gas", "surface", "uncertainty", "deterministic"]


def _run(*args):
    return subprocess.run(["roughcontact", *args], check=True, capture_output=True, text=True).stdout


def _commands():
    text = _run("--help").split("Commands:")[1].split("Options:")[0]
    return [(m.group(1), m.group(2).strip()) for m in re.finditer(r"^  (\S+)\s+(.*)$", text, re.M) if m.group(1) != "help"]


def _cell(text):
    return str(text).replace("|", "\\|").replace("\n", " ")


def generate(path):
    from roughcontact import _roughcontact

    out = [
        "# Command-line reference",
        "",
        "Generated at each build from the tool itself: every command's `--help` and, for the",
        "commands that take a case, the library's parameter table (one key, three spellings:",
        "the flag, the TOML key of a case file, the Python keyword). Numbers are SI or carry a",
        "unit (`25mm`, `112.1GPa`, `50N`, `100torr`, `400K`).",
        "",
        "```text",
        _run("--version").strip(),
        "```",
        "",
    ]
    for name, about in _commands():
        out += [f"## `roughcontact {name}`", "", _cell(about), "", "```text", _run(name, "--help").rstrip(), "```", ""]
        if name in CASE_COMMANDS:
            out += ["| flag | TOML key | Python keyword | kind | meaning |", "|---|---|---|---|---|"]
            for p in _roughcontact._params(name):
                choices = f" (one of {', '.join('`' + c + '`' for c in p['choices'])})" if p["choices"] else ""
                out.append(f"| `{p['cli']}` | `{p['toml']}` | `{p['python']}` | {_cell(p['kind'])} | "
                           f"{_cell(p['help'])}{choices} |")
            out.append("")
    text = "\n".join(out) + "\n"
    if not path.exists() or path.read_text() != text:
        path.write_text(text)


def _inited(app):
    generate(Path(app.srcdir) / "reference" / "cli.md")


def setup(app):
    app.connect("builder-inited", _inited)
    return {"parallel_read_safe": True, "version": "1"}
