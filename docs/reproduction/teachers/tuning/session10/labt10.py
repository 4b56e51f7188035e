"""Lab teachers of the tenth session: replay the bag that oracle.py chose for this seed."""

from pathlib import Path

from currigen.teachers.file_teacher import FileTeacher

HERE = Path(__file__).resolve().parent


def replay(*, seed: int, tag: str):
    return FileTeacher(HERE / "oracle" / tag / f"bag_{seed}.txt", seed=seed)
