"""Tuning sets for the procedural teacher (never builtin:test)."""
import numpy as np
from currigen.domains.navigation.arena._motifs import generate_arena, ARENA_KINDS
from currigen.domains.navigation.arena import save_arenas, parse_grid

rng = np.random.default_rng(90210)
arenas = []
for kind in ARENA_KINDS:
    for d in (0.25, 0.5, 0.75):
        arenas.append(generate_arena(rng, kind=kind, difficulty=d, name=f"lab_{kind}_{int(d*100)}"))
save_arenas(arenas, "lab_motifs.txt")

def grid(lines):
    assert len(lines) == 15 and all(len(l) == 15 for l in lines), [len(l) for l in lines]
    return "|".join(lines)

foreign = {
 "stairs": [
  "eeeeeeeeeeeeeet",
  "eeeeeeeeeeeeeee",
  "eeeeeeeeeeewwww",
  "eeeeeeeeeeweeee",
  "eeeeeeeeeeweeee",
  "eeeeeeewwwweeee",
  "eeeeeeweeeeeeee",
  "eeeeeeweeeeeeee",
  "eeewwwweeeeeeee",
  "eeweeeeeeeeeeee",
  "eeweeeeeeeeeeee",
  "eeweeeeeeeeeeee",
  "eeeeeeeeeeeeeee",
  "seeeeeeeeeeeeee",
  "eeeeeeeeeeeeeee"],
 "cross": [
  "eeeeeeeeeeeeeee",
  "eeeeeeeeeeeeeee",
  "eeeeeeeweeeeeee",
  "eeeeeeeweeeteee",
  "eeeeeeeweeeeeee",
  "eeeeeeeweeeeeee",
  "eeeeeeeweeeeeee",
  "eewwwwwwwwwwwee",
  "eeeeeeeweeeeeee",
  "eeeeeeeweeeeeee",
  "eeeeeeeweeeeeee",
  "eeeseeeweeeeeee",
  "eeeeeeeweeeeeee",
  "eeeeeeeeeeeeeee",
  "eeeeeeeeeeeeeee"],
 "boxed_start": [
  "eeeeeeeeeeeeeee",
  "eeeeeeeeeeeeeee",
  "eeeeeeeeeeeeeee",
  "eeeeeeeeeeeeeee",
  "eeeewwwwwwweeee",
  "eeeeweeeeeweeee",
  "eeeeweeeeeweeee",
  "eeeeweeseeeeeee",
  "eeeeweeeeeweeee",
  "eeeeweeeeeweeee",
  "eeeewwwwwwweeee",
  "eeeeeeeeeeeeeee",
  "eeeeeeeeeeeeeee",
  "eteeeeeeeeeeeee",
  "eeeeeeeeeeeeeee"],
 "corner_pocket": [
  "eeeeeeeeeeweeet",
  "eeeeeeeeeeweeee",
  "eeeeeeeeeeweeee",
  "eeeeeeeeeeweeee",
  "eeeeeeeeeewweee",
  "eeeeeeeeeeeeeee",
  "eeeeeeeeeeeeeee",
  "eeeeeeeeeeeeeee",
  "eeeeeeeeeeeeeee",
  "eeeeeeeeeeeeeee",
  "eeeeeeeeeeeeeee",
  "eeeeeeeeeeeeeee",
  "eeeeeeeeeeeeeee",
  "eseeeeeeeeeeeee",
  "eeeeeeeeeeeeeee"],
 "h_shape": [
  "eeeeeeeeeeeeeee",
  "eeeweeeeeeeweee",
  "eeeweeeeeeeweee",
  "eeeweeeeeeeweee",
  "eeeweeeteeeweee",
  "eeeweeeeeeeweee",
  "eeewwwwewwwweee",
  "eeeweeeeeeeweee",
  "eeeweeeeeeeweee",
  "eeeweeeseeeweee",
  "eeeweeeeeeeweee",
  "eeeweeeeeeeweee",
  "eeeweeeeeeeweee",
  "eeeeeeeeeeeeeee",
  "eeeeeeeeeeeeeee"],
 "funnel": [
  "eeeeeeeeeeeeeee",
  "eeeeeeeeeeeeeee",
  "eweeeeeeeeeeeee",
  "eeweeeeeeeeeeee",
  "eeeweeeeeeeeeee",
  "eeeewwwwwwweeee",
  "eeeeeeeeeeeweee",
  "eeseeeeeeeeeeet",
  "eeeeeeeeeeeweee",
  "eeeewwwwwwweeee",
  "eeeweeeeeeeeeee",
  "eeweeeeeeeeeeee",
  "eweeeeeeeeeeeee",
  "eeeeeeeeeeeeeee",
  "eeeeeeeeeeeeeee"],
 "t_field": [
  "eeeeeeeeeeeeeee",
  "eeeeeeeeeeeeeee",
  "eewwweeeewwweee",
  "eeeweeeeeeweeee",
  "eeeweeeeeeweete",
  "eeeeeeeeeeeeeee",
  "eeeeeewwweeeeee",
  "eeeeeeeweeeeeee",
  "eeeeeeeweeeeeee",
  "eeeeeeeeeeeeeee",
  "eewwweeeewwweee",
  "eeeweeeeeeweeee",
  "eseweeeeeeweeee",
  "eeeeeeeeeeeeeee",
  "eeeeeeeeeeeeeee"],
 "behind_wall": [
  "eeeeeeeeeeeeeee",
  "eeeeeeeeeeeeeee",
  "eeeeeeeeeeeeeee",
  "eeeeeeeeeeeeeee",
  "eeeeeeeeeeeeeee",
  "eeeeeeewweeeeee",
  "eeeeeeeweeeeeee",
  "eeeseeeweteeeee",
  "eeeeeeeweeeeeee",
  "eeeeeeewweeeeee",
  "eeeeeeeeeeeeeee",
  "eeeeeeeeeeeeeee",
  "eeeeeeeeeeeeeee",
  "eeeeeeeeeeeeeee",
  "eeeeeeeeeeeeeee"],
}
fa = [parse_grid(grid(v), name=f"foreign_{k}") for k, v in foreign.items()]
save_arenas(fa, "lab_foreign.txt")
print(len(arenas), len(fa))
