"""Sphinx configuration of the roughcontact documentation site (MyST Markdown).

Built by scripts/docs.sh (and CI) with the release binary and the installed Python
package: the CLI reference is generated from the binary (`_ext/cli_reference.py`), the
Python API reference from the package's docstrings (autodoc), the shell examples are run
at build time (sphinxcontrib-programoutput) and the Python examples by the doctest
builder, so no example can rot. Warnings are errors (`-W`), broken internal links too.
"""

import os
import shutil
import sys
from pathlib import Path

DOCS = Path(__file__).resolve().parent
ROOT = DOCS.parent
sys.path.insert(0, str(DOCS / "_ext"))

# the binary the examples run: $ROUGHCONTACT_BIN, else the workspace's release build
BIN = Path(os.environ.get("ROUGHCONTACT_BIN", ROOT / "target" / "release" / "roughcontact"))
if not BIN.exists():
    raise RuntimeError(f"{BIN}: build the CLI first (cargo build --release -p roughcontact-cli)")
os.environ["PATH"] = f"{BIN.parent}{os.pathsep}{os.environ['PATH']}"
if BIN.name != "roughcontact" and shutil.which("roughcontact") is None:
    raise RuntimeError(f"{BIN}: the examples call it as `roughcontact`")

project = "roughcontact"
author = "the roughcontact developers"
copyright = "2026, the roughcontact developers"
release = "0.1.0"

extensions = [
    "myst_parser",
    "sphinx.ext.autodoc",
    "sphinx.ext.doctest",
    "sphinx.ext.mathjax",
    "sphinxcontrib.programoutput",
    "cli_reference",
]
myst_enable_extensions = ["dollarmath", "colon_fence", "deflist"]
myst_heading_anchors = 3
source_suffix = {".md": "markdown"}
root_doc = "index"
exclude_patterns = ["_build", "figures/*.csv", "**/README.md"]
html_theme = "alabaster"
html_title = "roughcontact"
html_theme_options = {"description": "Contact mechanics and thermal contact resistance of rough surfaces"}
# the shell examples run from the repository's root (their paths are the README's)
programoutput_use_ansi = False
autodoc_member_order = "bysource"
autodoc_typehints = "none"
# a link to a missing page or heading is an error under -W. Only one warning is let
# through: architecture.md's ```crates and ```modules blocks are named for the test that
# reads them (crates/roughcontact/tests/architecture.rs), not for a highlighter
suppress_warnings = ["misc.highlighting_failure"]
