"""The documentation stands on its own: every key the scene parser accepts, and every value
it chooses among, is in docs/scene-format.md; every link of the README and docs/ stays in
the repository and leads to a file that exists; every subcommand's --help gives every
option its default."""

import os
import re
import subprocess

from conftest import EXE, SOURCE_DIR

PARSERS = ["src/io/scene_file.cpp", "src/io/daylight_input.cpp"]


def literal_lists(call):
    """The string literals of the brace lists in every `call(...)` of the parsers."""
    found = {}
    for parser in PARSERS:
        text = open(os.path.join(SOURCE_DIR, parser), encoding="utf-8").read()
        for m in re.finditer(re.escape(call) + r"\(", text):
            # The call's arguments, to its closing parenthesis.
            depth, end = 0, m.end() - 1
            for end in range(m.end() - 1, len(text)):
                depth += {"(": 1, ")": -1}.get(text[end], 0)
                if depth == 0:
                    break
            args = text[m.end() : end]
            braces = re.findall(r"\{([^{}]*)\}", args)
            line = text.count("\n", 0, m.start()) + 1
            for b in braces:
                for word in re.findall(r'"([^"\\]*)"', b):
                    found.setdefault(word, f"{parser}:{line}")
    return found


def scene_format():
    return open(os.path.join(SOURCE_DIR, "docs", "scene-format.md"), encoding="utf-8").read()


def assert_documented(call, what, at_least):
    found = literal_lists(call)
    assert len(found) > at_least, f"the parser's {what} were not found"
    doc = scene_format()
    missing = [f"{k} ({where})" for k, where in sorted(found.items()) if f"`{k}`" not in doc]
    assert not missing, f"{what} missing from docs/scene-format.md: " + ", ".join(missing)


def test_every_key_the_parser_accepts_is_documented():
    assert_documented("check_map", "keys", 60)


def test_every_choice_the_parser_offers_is_documented():
    assert_documented("choice", "values", 20)


def markdown_files():
    yield os.path.join(SOURCE_DIR, "README.md")
    docs = os.path.join(SOURCE_DIR, "docs")
    for name in sorted(os.listdir(docs)):
        if name.endswith(".md"):
            yield os.path.join(docs, name)


def test_links_stay_in_the_repository_and_resolve():
    root = os.path.realpath(SOURCE_DIR)
    bad = []
    for path in markdown_files():
        text = open(path, encoding="utf-8").read()
        for target in re.findall(r"\]\(([^)\s]+)\)", text):
            where = f"{os.path.relpath(path, root)}: {target}"
            if "://" in target or target.startswith("mailto:"):
                bad.append(where + " (leaves the repository)")
                continue
            file = target.split("#")[0]
            if not file:
                continue
            full = os.path.realpath(os.path.join(os.path.dirname(path), file))
            if not full.startswith(root + os.sep):
                bad.append(where + " (outside the repository)")
            elif not os.path.exists(full):
                bad.append(where + " (no such file)")
        for word in ("../shared", "MODEL.md", "DESIGN.md"):
            if word in text:
                bad.append(f"{os.path.relpath(path, root)}: names {word}, which a clone lacks")
    assert not bad, "\n".join(bad)


def test_the_docs_the_readme_promises_exist():
    readme = open(os.path.join(SOURCE_DIR, "README.md"), encoding="utf-8").read()
    for doc in ("physics.md", "scene-format.md", "results.md", "python.md", "commands.md"):
        assert os.path.exists(os.path.join(SOURCE_DIR, "docs", doc)), doc
        assert f"docs/{doc}" in readme, doc


def help_text(*args):
    p = subprocess.run([EXE, *args, "--help"], capture_output=True, text=True, timeout=60)
    assert p.returncode == 0, p.stderr
    return p.stdout


def test_every_option_of_every_subcommand_has_its_default():
    top = help_text()
    commands = re.findall(r"^\s{2}(\w+)\s{2,}", top.split("Subcommands:")[1], re.M)
    assert set(commands) >= {"run", "sweep", "check", "fresnel"}, top
    for command in commands:
        text = help_text(command)
        # An option's line, and the next when its description is put there.
        entries = []
        for line in text.split("Options:")[1].splitlines():
            if re.match(r"^\s{2}-", line):
                entries.append(line.strip())
            elif entries and re.match(r"^\s{6,}\S", line):
                entries[-1] += " " + line.strip()
        assert len(entries) > 2, text
        for entry in entries:
            if entry.startswith("-h,--help"):
                continue
            assert "default" in entry or "required" in entry.lower(), f"{command}: {entry}"


def test_version():
    p = subprocess.run([EXE, "--version"], capture_output=True, text=True, timeout=60)
    assert p.returncode == 0
    import stokeslux

    assert p.stdout.strip() == f"stokeslux {stokeslux.__version__}"
