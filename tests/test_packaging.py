"""An installed dragon_mj (a wheel, outside any checkout) finds its model and stage and answers question 1."""

from __future__ import annotations

import subprocess
import sys
import zipfile

import pytest

from conftest import REPO


@pytest.fixture(scope="module")
def installed(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("install")
    subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps", "--quiet", "-w", str(tmp), str(REPO)],
                   check=True, capture_output=True, timeout=600)
    wheel = next(tmp.glob("dragon_mj-*.whl"))
    target = tmp / "site"
    subprocess.run([sys.executable, "-m", "pip", "install", "--no-deps", "--quiet", "--target", str(target),
                    str(wheel)], check=True, capture_output=True, timeout=600)
    return wheel, target


def test_wheel_holds_every_module_and_the_data(installed):
    wheel, _ = installed
    names = set(zipfile.ZipFile(wheel).namelist())
    for module in ("dragon_mj/questions/termination.py", "dragon_mj/questions/pitch.py", "dragon_mj/questions/speed/__init__.py",
                   "dragon_mj/data/bench_dragon.xml", "dragon_mj/data/stage.xml", "dragon_mj/run.py"):
        assert module in names


def test_installed_package_finds_its_model_and_answers(installed, tmp_path):
    _, target = installed
    code = ("import sys; sys.path.insert(0, sys.argv[1]);"
            "from dragon_mj import api; from dragon_mj.outputs.render.locations import STAGE_PATH;"
            "from dragon_mj.model.generate import default_model_path;"
            "p = default_model_path(); assert p.is_file() and sys.argv[1] in str(p), p;"
            "assert STAGE_PATH.is_file() and sys.argv[1] in str(STAGE_PATH);"
            "q = api.question1(api.load()); print(q.tables['位置'].loc['龙头x (m)', '300 s'])")
    proc = subprocess.run([sys.executable, "-c", code, str(target)], cwd=tmp_path, capture_output=True, text=True,
                          timeout=300)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.strip() == "4.420274"
