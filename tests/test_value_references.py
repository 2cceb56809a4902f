"""Value references are published: importers, SSP files and scripts address variables by
them. Every committed model description keeps the reference of each variable listed in
tests/value-references.txt, a ledger written by hand (the build tool regenerates the
descriptions, never the ledger), so a variable that moves, or one removed, fails here."""

import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent


def ledger():
    sections, current = {}, None
    for line in (ROOT / "tests" / "value-references.txt").read_text().splitlines():
        if not line.strip() or line.startswith("#"):
            continue
        if line.startswith("["):
            current = sections.setdefault(line.strip("[]"), {})
            continue
        vr, name = line.split(maxsplit=1)
        assert name not in current, f"{name} is listed twice"
        current[name] = int(vr)
    return sections


def declared(path):
    root = ET.parse(path).getroot()
    return {v.get("name"): int(v.get("valueReference")) for v in root.find("ModelVariables")}


@pytest.mark.parametrize("description", sorted(ledger()))
def test_every_published_value_reference_stays_with_its_variable(description):
    listed = ledger()[description]
    now = declared(ROOT / "modelDescription" / description)
    moved = {n: (vr, now[n]) for n, vr in listed.items() if n in now and now[n] != vr}
    gone = sorted(set(listed) - set(now))
    new = sorted(set(now) - set(listed))
    assert not moved, f"{description}: value references changed (listed, now): {moved}"
    assert not gone, f"{description}: published variables removed: {gone}"
    assert not new, f"{description}: new variables not in tests/value-references.txt (append them): {new}"
    taken = {}
    for n, vr in now.items():
        assert vr not in taken, f"{description}: {n} and {taken[vr]} share value reference {vr}"
        taken[vr] = n


def test_the_ledger_covers_every_committed_description():
    assert set(ledger()) == {p.name for p in (ROOT / "modelDescription").glob("*.xml")}
