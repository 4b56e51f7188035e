import sys, glob, json
from currigen.domains.navigation.arena import resolve_arenas
from pathlib import Path
LABDIR = Path(__file__).resolve().parent.parent
def ring(c): return min(c[0], c[1], 14-c[0], 14-c[1])
def stats(name, arenas):
    t=[ring(a.target_cell) for a in arenas]; s=[ring(a.start_cell) for a in arenas]
    print(f"{name:28s} n={len(arenas):3d} target ring0 {sum(x==0 for x in t)/len(t):.2f} ring<=1 {sum(x<=1 for x in t)/len(t):.2f}  start ring<=1 {sum(x<=1 for x in s)/len(s):.2f}")
stats("lab_motifs", resolve_arenas(str(LABDIR / "lab_motifs.txt")))
stats("lab_foreign", resolve_arenas(str(LABDIR / "lab_foreign.txt")))
stats("classic", resolve_arenas("builtin:classic"))
stats("expert", resolve_arenas("builtin:expert"))
stats("appendix", resolve_arenas("campaigns/paper-appendix.txt"))
for tag in sys.argv[1:]:
    ar=[]
    for d in sorted(glob.glob(f"{tag}/seed_*")):
        ar+=resolve_arenas(f"run:{d}")
    stats(tag.split("/")[-1], ar)
