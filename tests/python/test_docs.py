"""The README is a front page and the docs hold together: every relative link resolves, the
README stays short, and the pages speak of the project as it is (no issue numbers, no dated
lab notes)."""
import re

import pytest

from conftest import ROOT

PAGES = [ROOT / "README.md", ROOT / "ARCHITECTURE.md", *sorted((ROOT / "docs").glob("*.md"))]
LINK = re.compile(r"\[[^\]]*\]\(([^)\s]+)\)")


def links(page):
    for target in LINK.findall(page.read_text()):
        if re.match(r"^[a-z]+:", target) or target.startswith("#"):
            continue
        yield target


@pytest.mark.parametrize("page", PAGES, ids=lambda p: p.relative_to(ROOT).as_posix())
def test_every_relative_link_resolves(page):
    missing = [t for t in links(page) if not (page.parent / t.split("#")[0]).exists()]
    assert not missing, f"{page.name}: links to nothing: {missing}"


def test_every_docs_page_is_reached_from_the_readme_or_another_page():
    reached = {(p.parent / t.split("#")[0]).resolve() for p in PAGES for t in links(p)}
    orphans = [p.name for p in (ROOT / "docs").glob("*.md") if p.resolve() not in reached]
    assert not orphans, f"no page links to {orphans}"


def test_the_readme_is_a_front_page():
    lines = (ROOT / "README.md").read_text().splitlines()
    assert len(lines) <= 200, f"README.md has {len(lines)} lines; the rest belongs in docs/"


@pytest.mark.parametrize("page", PAGES, ids=lambda p: p.relative_to(ROOT).as_posix())
def test_no_issue_numbers_or_dated_notes(page):
    text = page.read_text()
    assert not re.search(r"\bissues? \d+", text, re.I), re.search(r".{0,40}\bissues? \d+.{0,40}", text, re.I).group(0)
    assert not re.search(r"\b20\d\d-\d\d-\d\d\b", text), re.search(r".{0,40}\b20\d\d-\d\d-\d\d\b.{0,40}", text).group(0)


def test_the_architecture_map_names_every_module_and_only_modules_that_exist():
    """Every source file of src/ is named in ARCHITECTURE.md's map (its layers diagram), and every
    file the map names exists: the map cannot drift from the code."""
    block = (ROOT / "ARCHITECTURE.md").read_text().split("```")[1]
    words = set(re.findall(r"\w+", block))
    sources = [p for p in (ROOT / "src").rglob("*.rs") if p.stem not in ("mod", "lib")]
    unnamed = [p.relative_to(ROOT).as_posix() for p in sources if p.stem not in words]
    assert not unnamed, f"ARCHITECTURE.md's map does not name {unnamed}"
    stems = {p.name for p in sources} | {"mod.rs", "lib.rs"}
    stale = [f for f in set(re.findall(r"[\w/]+\.rs\b", block)) if f.split("/")[-1] not in stems]
    assert not stale, f"ARCHITECTURE.md's map names files that do not exist: {stale}"


def test_the_layers_depend_on_each_other_as_the_map_says():
    """physics and numerics use no FMI type and no car; the component models (Battery, Motor,
    Engine) never reach into vehicle: ARCHITECTURE.md's rule by role, held by the code."""
    banned = re.compile(r"\buse crate::(vehicle|models|fmi2|variables|model)\b|fmi_enum!|crate::(vehicle|models|fmi2)::")
    crossing = []
    for layer in ("physics", "numerics"):
        for p in (ROOT / "src" / layer).rglob("*.rs"):
            code = "\n".join(line for line in p.read_text().splitlines() if not line.lstrip().startswith("//"))
            if banned.search(code):
                crossing.append(p.relative_to(ROOT).as_posix())
    for name in ("battery", "motor", "engine"):
        p = ROOT / "src" / "models" / f"{name}.rs"
        if "crate::vehicle" in p.read_text():
            crossing.append(p.relative_to(ROOT).as_posix())
    assert not crossing, f"against the layers' rule: {crossing}"
