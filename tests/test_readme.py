"""The README's two commands are the ones CI and users run."""

from __future__ import annotations

from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
TEST_COMMAND = 'pip install torch==2.14.1 torchvision==0.29.1 && pip install -c constraints.txt -e ".[appliance,train,dev]" && pytest'
MAIN_COMMAND = 'pip install -c constraints.txt ".[appliance]" && tomato-edge run --demo'


def test_readme_opens_with_the_two_commands():
    readme = (ROOT / "README.md").read_text()
    head = readme[: readme.find("\n## ", 1)]
    assert MAIN_COMMAND in head and TEST_COMMAND in head


def test_ci_runs_the_readme_test_command():
    ci = (ROOT / ".ci" / "run").read_text().splitlines()
    assert TEST_COMMAND in ci


def test_readme_config_reference_is_generated_from_the_config():
    from edge.config import config_reference_markdown

    readme = (ROOT / "README.md").read_text()
    start, end = "<!-- config-reference:start -->\n", "<!-- config-reference:end -->"
    assert start in readme and end in readme
    block = readme[readme.index(start) + len(start):readme.index(end)]
    assert block.strip() == config_reference_markdown().strip(), (
        "README config reference is stale: regenerate it with `tomato-edge config --reference`")
