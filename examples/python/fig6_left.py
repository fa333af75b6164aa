"""The paper's Fig. 6 (left): ‖ē(τ)‖ of Sim1 with every β̇_di filtered (e¹) and with the simplified
implementation, β̇_d1 filtered and β̇_d2,3 := 0 (e²). Writes fig6_left.png into --out."""
import argparse, os
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import ntrailer

args = argparse.ArgumentParser()
args.add_argument("--out", default="results/fig6-left"); args.add_argument("--quick", action="store_true")
args = args.parse_args()
sets = {"horizon": 6} if args.quick else {}  # --quick: a short horizon for CI
for label, config in [("$e^1$: all filtered", "sim1"), ("$e^2$: simplified", "sim1-simplified")]:
    r = ntrailer.run(f"configs/paper/{config}.yaml", set=sets)
    plt.semilogy(r.timeseries["t"], r.timeseries["e_norm"], label=label)
    print(f"{config}: {r.termination['reason']}, ||e(T)|| = {r.summary['e_norm_final']:.3e}")
plt.xlabel("τ [s]"); plt.ylabel("‖ē(τ)‖"); plt.legend(); plt.grid(True, which="both", lw=0.3)
os.makedirs(args.out, exist_ok=True); plt.savefig(os.path.join(args.out, "fig6_left.png"), dpi=110)
