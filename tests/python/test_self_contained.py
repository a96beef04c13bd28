"""A plain clone must build, test and regenerate on its own: no code, test or
script of the repository may read the project's shared data folder that sits beside the clone
in the development setup (a plain clone has none).
Measured data live in data/ (each folder with its source and licence)."""
import os
import re

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
SKIP_DIRS = {".git", "target", ".venv", "out", "__pycache__", "node_modules"}
CODE = (".rs", ".py", ".sh", ".toml", ".cfg", ".json")
# A path into that folder: parent-relative, its data/ or design/ subfolders, or a path join with
# the folder name as a separate argument. The name is assembled here so that this file does not
# itself contain such a path.
NAME = "sha" + "red"
PATTERN = re.compile(r"\.\./" + NAME + "|" + NAME + "/data|" + NAME + r"/design|[\"']" + NAME + r"[\"']\s*,")


def test_no_code_reads_the_shared_folder():
    offenders = []
    for d, dirs, files in os.walk(ROOT):
        dirs[:] = [x for x in dirs if x not in SKIP_DIRS]
        for f in files:
            if not f.endswith(CODE):
                continue
            p = os.path.join(d, f)
            with open(p, encoding="utf-8", errors="replace") as fh:
                for n, line in enumerate(fh, 1):
                    if PATTERN.search(line):
                        offenders.append(f"{os.path.relpath(p, ROOT)}:{n}: {line.strip()}")
    assert not offenders, "\n".join(offenders)


def test_the_data_the_tests_read_is_in_the_repository():
    for rel in ["data/mcalister-10022/frame10022_cl.csv", "data/glasgow-0501/05014061_measured.csv",
                "data/nasa-inflow/nasa_report_rotor_inflow_data_mu_015.csv",
                "data/osu-ls417/L417_C150_AD15_static.csv", "data/osu-s809/S809_AD15_static.csv"]:
        assert os.path.getsize(os.path.join(ROOT, rel)) > 0, rel
    for d in os.listdir(os.path.join(ROOT, "data")):
        if os.path.isdir(os.path.join(ROOT, "data", d)):
            readme = os.path.join(ROOT, "data", d, "README.md")
            assert os.path.exists(readme), f"data/{d} has no README (source and licence)"
            assert "icen" in open(readme).read(), f"data/{d}/README.md names no licence"
