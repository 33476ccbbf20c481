"""The README's 15.5.2 study from Python: shadow-map size against the error at the shadow's boundary, and what
each size costs. Runs as a plain script (python3 examples/notebook.py [WIDTH]) or cell by cell in a notebook;
draws the trade-off with matplotlib when it is installed (examples/notebook_15.5.2.png).

The module is built with the project (build/python/); run with PYTHONPATH=build/python, or after
`cmake --install build`."""
import sys

import rastertruth as rt

width = int(sys.argv[1]) if len(sys.argv) > 1 else 128
scene = rt.load_scene("fig15_11_shadow_mapping", set={"camera.width": width, "camera.height": width})
rows = rt.sweep(scene, vary={"lights.0.shadow.map_size": [256, 512, 1024, 2048]}, repeat=3)
rows = rows.to_dict("records") if hasattr(rows, "to_dict") else rows  # a DataFrame when pandas is present

print(f"fig15_11 at {width} x {width}: shadow-map size against the error at the shadow's boundary")
print(f"{'map size':>8} {'shadow pass ms':>14} {'raster ms':>9} {'rmse all':>9} {'rmse shadow_boundary':>20}")
for r in rows:
    print(f"{r['lights.0.shadow.map_size']:>8} {r['raster.shadow_ms']:>14.2f} {r['raster.total_ms']:>9.2f} "
          f"{r['all.rmse']:>9.5f} {r['masks.shadow_boundary.rmse']:>20.5f}")

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    print("(matplotlib is not installed: no plot)")
else:
    fig, ax = plt.subplots(figsize=(5, 3.5))
    ax.plot([r["raster.total_ms"] for r in rows], [r["masks.shadow_boundary.rmse"] for r in rows], "o-")
    for r in rows:
        ax.annotate(str(r["lights.0.shadow.map_size"]), (r["raster.total_ms"], r["masks.shadow_boundary.rmse"]))
    ax.set_xlabel("raster time, ms (median)")
    ax.set_ylabel("RMSE at the shadow boundary")
    ax.set_title("15.5.2: shadow-map size")
    fig.tight_layout()
    fig.savefig("examples/notebook_15.5.2.png" if len(sys.argv) < 3 else sys.argv[2])
    print("plot written")
