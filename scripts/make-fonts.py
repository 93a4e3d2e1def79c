#!/usr/bin/env python3
"""The pages' own fonts: subsets of free fonts holding exactly the characters the site uses.

A page must look the same on every machine, with or without CJK fonts installed, so the site
ships its fonts (assets/fonts/, used by examples/common/fonts.css) instead of naming system
ones. This script collects every character of the pages' text and cuts three families to it:

  gyrogl Sans     Noto Sans CJK SC Regular and Bold (SIL OFL 1.1, assets/fonts/OFL.txt):
                  Latin and Chinese text;
  gyrogl Symbols  DejaVu Sans and DejaVu Sans Bold (assets/fonts/LICENSE-DejaVu.txt): the few
                  characters Noto Sans CJK lacks (superscript T, subscript digits, ...);
  gyrogl Mono     DejaVu Sans Mono: the matrix and vector readouts (and, last in the
                  pages' font list, the odd character neither of the others has).

Where the characters come from: every file under examples/ (html, js, css: the English and
Chinese string tables, the gallery), under src/ (error messages shown on the pages) and
docs/*.md (the Notes page), plus lil-gui's stylesheet (its icons) and all of printable ASCII.
A new page or string only needs a re-run:

    python3 scripts/make-fonts.py

(needs fontTools and brotli: Debian `python3-fonttools python3-brotli`, and the source fonts
from Debian `fonts-noto-cjk` and `fonts-dejavu-core`; paths can be overridden with the
environment variables NOTO_CJK_REGULAR, NOTO_CJK_BOLD, DEJAVU_DIR). It also writes
assets/fonts/coverage.json, the characters each file holds, for reviewers; the browser test
test/browser/fonts.test.js reads the fonts' own character maps instead.
"""

import json
import os
import re
import sys
from pathlib import Path

try:
    from fontTools import subset
    from fontTools.ttLib import TTFont
    import brotli  # noqa: F401  (fontTools needs it to write woff2)
except ImportError as err:
    sys.exit(
        f"make-fonts.py: {err}. Install fontTools and brotli (Debian: apt-get install python3-fonttools "
        "python3-brotli; pip: pip install fonttools brotli), or run the system Python (/usr/bin/python3)."
    )

ROOT = Path(__file__).resolve().parent.parent
OUT = ROOT / "assets" / "fonts"
NOTO_DIR = Path("/usr/share/fonts/opentype/noto")
DEJAVU_DIR = Path(os.environ.get("DEJAVU_DIR", "/usr/share/fonts/truetype/dejavu"))
NOTO = {
    400: Path(os.environ.get("NOTO_CJK_REGULAR", NOTO_DIR / "NotoSansCJK-Regular.ttc")),
    700: Path(os.environ.get("NOTO_CJK_BOLD", NOTO_DIR / "NotoSansCJK-Bold.ttc")),
}
NOTO_FACE = "Noto Sans CJK SC"  # the Simplified Chinese face of the collection
DEJAVU = {400: DEJAVU_DIR / "DejaVuSans.ttf", 700: DEJAVU_DIR / "DejaVuSans-Bold.ttf"}
DEJAVU_MONO = DEJAVU_DIR / "DejaVuSansMono.ttf"

TEXT_FILES = re.compile(r"\.(html|js|mjs|css|md|json)$")
SKIP_DIRS = {"node_modules", "thumbs", "dist"}


def source_files():
    """Every text file whose characters may reach a page, sorted for a stable output."""
    files = []
    for top in ("examples", "src"):
        for path in sorted((ROOT / top).rglob("*")):
            if path.is_file() and TEXT_FILES.search(path.name) and not SKIP_DIRS & set(path.parts):
                files.append(path)
    docs = ROOT / "docs"
    if docs.is_dir():
        files += sorted(docs.glob("*.md"))
    return files


def lil_gui_icons():
    """The characters lil-gui draws with CSS `content` (its icon font is not loaded, see demo.js)."""
    css = ROOT / "node_modules" / "lil-gui" / "dist" / "lil-gui.css"
    if not css.exists():
        sys.exit(f"make-fonts.py: {css} is missing; run `npm ci` first")
    return set("".join(re.findall(r'content:\s*"([^"]*)"', css.read_text("utf-8"))))


def page_characters():
    chars = {chr(c) for c in range(0x20, 0x7F)}  # printable ASCII, whatever the sources hold
    chars |= lil_gui_icons()
    for path in source_files():
        text = path.read_text("utf-8")
        chars |= {ch for ch in text if ord(ch) >= 0xA0}
    # Controls and joiners are not drawn; U+FEFF (a BOM) and variation selectors included.
    return {ch for ch in chars if not re.match(r"[\u00ad\u200b-\u200f\u2028-\u202e\u2060-\u206f\ufe00-\ufe0f\ufeff]", ch)}


# Noto Sans CJK SC draws these full-width (the Chinese form), which leaves a gap after an
# English apostrophe; DejaVu Sans (the Symbols file) draws them at the width of Latin text.
PROPORTIONAL = set("\u2018\u2019\u201c\u201d")


def open_font(path, face=None):
    if not path.exists():
        sys.exit(f"make-fonts.py: source font {path} not found (Debian: fonts-noto-cjk / fonts-dejavu-core)")
    if path.suffix.lower() == ".ttc":
        for number in range(64):
            try:
                font = TTFont(path, fontNumber=number, lazy=False, recalcTimestamp=False)
            except Exception:
                break
            if font["name"].getDebugName(1) == face:
                return font
        sys.exit(f"make-fonts.py: no face named {face!r} in {path}")
    return TTFont(path, lazy=False, recalcTimestamp=False)


def write_subset(font, chars, name):
    options = subset.Options()
    options.flavor = "woff2"
    options.hinting = False  # the same outlines whatever the machine's hinting settings
    options.desubroutinize = True  # smaller after brotli
    options.layout_features = ["kern", "liga", "locl", "ccmp", "mark", "mkmk", "calt", "halt", "vhal"]
    options.name_IDs = [0, 1, 2, 3, 4, 5, 6, 13, 14]  # keep the copyright and licence records
    options.notdef_outline = True
    sub = subset.Subsetter(options)
    sub.populate(unicodes=[ord(c) for c in chars])
    sub.subset(font)
    path = OUT / name
    font.flavor = "woff2"
    font.save(path)
    return path


def main():
    OUT.mkdir(parents=True, exist_ok=True)
    chars = page_characters()
    report = {"characters": "".join(sorted(chars)), "files": {}}

    noto_cmap = set()
    for weight, path in NOTO.items():
        font = open_font(path, NOTO_FACE)
        cmap = {chr(c) for c in font.getBestCmap()} - PROPORTIONAL
        noto_cmap = cmap
        held = chars & cmap
        write_subset(font, held, f"gyrogl-sans-{weight}.woff2")
        report["files"][f"gyrogl-sans-{weight}.woff2"] = "".join(sorted(held))

    rest = chars - noto_cmap
    for weight, path in DEJAVU.items():
        font = open_font(path)
        held = rest & {chr(c) for c in font.getBestCmap()}
        write_subset(font, held, f"gyrogl-symbols-{weight}.woff2")
        report["files"][f"gyrogl-symbols-{weight}.woff2"] = "".join(sorted(held))

    mono = open_font(DEJAVU_MONO)
    held = chars & {chr(c) for c in mono.getBestCmap()}
    write_subset(mono, held, "gyrogl-mono-400.woff2")
    report["files"]["gyrogl-mono-400.woff2"] = "".join(sorted(held))
    # The page's font list is Sans, Symbols, Mono (fonts.css): a character is drawn with a
    # shipped font if any of the three holds it.
    missing = chars - set("".join(report["files"].values()))

    (OUT / "coverage.json").write_text(json.dumps(report, ensure_ascii=False, indent=2) + "\n", "utf-8")
    for name in report["files"]:
        size = (OUT / name).stat().st_size
        print(f"{name}: {len(report['files'][name])} characters, {size / 1024:.1f} KB")
    if missing:
        sys.exit(
            "make-fonts.py: no shipped font has these characters: "
            + " ".join(f"U+{ord(c):04X} {c}" for c in sorted(missing))
        )


if __name__ == "__main__":
    main()
