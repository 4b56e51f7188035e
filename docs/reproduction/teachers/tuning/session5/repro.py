"""Re-run one finished campaign run with today's code and say whether its metrics are identical."""
import json, sys, shutil
from pathlib import Path
from currigen.curriculum import RunConfig, run_curriculum
from currigen.teachers import make_teacher
from currigen.curriculum import TeacherOptions
old = Path(sys.argv[1]); out = Path(sys.argv[2])
cfg = json.loads((old / "config.json").read_text())
if out.exists(): shutil.rmtree(out)
rc = RunConfig(teacher=cfg["teacher"], feedback=cfg["feedback"], stages=cfg["stages"],
               evaluations=cfg["evaluations"], seed=cfg["seed"], test_cases=cfg["test_cases"], top_k=cfg["top_k"])
run_curriculum(rc, out)
a = json.loads((old / "summary.json").read_text())["stages"]
b = json.loads((out / "summary.json").read_text())["stages"]
keys = ("f_train", "f_test", "archive_best_test")
same = all(x["metrics"][k] == y["metrics"][k] for x, y in zip(a, b, strict=True) for k in keys)
print(old, "identical over all stages:", same)
