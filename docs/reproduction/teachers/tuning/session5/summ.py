import json, sys, collections, numpy as np
from scipy.stats import mannwhitneyu
rows=[json.loads(l) for l in open(__import__("pathlib").Path(__file__).with_name("results.jsonl"))]
by=collections.defaultdict(dict)
for r in rows: by[r["tag"]][r["seed"]]=r
keys=["f_train","f_lab","f_motif","f_foreign","arch_best","nodes","wall"]
base=sys.argv[1] if len(sys.argv)>1 else "v2_2k"
print(f"{'tag':16s} n  "+"  ".join(f"{k:>9s}" for k in keys)+"   p(f_lab vs base)  wins")
for tag, rs in by.items():
    v=list(rs.values())
    line=f"{tag:16s} {len(v):2d} "+"  ".join(f"{np.median([r[k] for r in v]):9.3f}" for k in keys)
    b=by.get(base)
    if b and tag!=base and tag.endswith(base.split("_")[-1]):
        x=[r["f_lab"] for r in v]; y=[r["f_lab"] for r in b.values()]
        p=mannwhitneyu(x,y).pvalue
        common=[s for s in rs if s in b]
        wins=sum(rs[s]["f_lab"]<b[s]["f_lab"] for s in common)
        line+=f"   {p:.3f}  {wins}/{len(common)}"
    print(line)
