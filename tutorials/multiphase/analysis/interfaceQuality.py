"""Interface-quality numbers shared by the instability analyses:
    voids            points of a dp/2 grid inside the box, at least dp from
                     its sides, farther than 1 dp from every particle (a
                     lattice leaves at most 0.71 dp);
    voidArea         their count times (dp/2)^2;
    isolatedShare    particles all of whose (at least 3) neighbours within
                     2 dp are of the other phase;
    interfaceLength  unlike pairs closer than 1.5 dp, times dp/3 (a straight
                     interface of a square lattice has 3 such pairs per dp);
    gapRatio         over the particles with a particle of the other phase
                     within 2 dp: the mean distance to the nearest one of the
                     other phase over the mean distance to the nearest one of
                     their own (1.155 on the initial lattice at a sine
                     interface; larger where the phases stand apart, the
                     interface gap of standard SPH)."""
import numpy as np
from scipy.spatial import cKDTree


def isolated(tree, x, phase, dp):
    nbrs = tree.query_ball_point(x[:, :2], 2 * dp)
    out = np.zeros(len(x), bool)
    for i, js in enumerate(nbrs):
        others = [j for j in js if j != i]
        out[i] = len(others) >= 3 and all(phase[j] != phase[i] for j in others)
    return out


def measures(x, phase, dp, lo, hi, periodicX=None):
    """The numbers above; 'keep'/'keepMask' mark the particles not isolated.
    periodicX: the period along x, for boxes periodic in x."""
    pts = x[:, :2].copy()
    box = None
    if periodicX:
        pts[:, 0] = np.mod(pts[:, 0] - lo[0], periodicX)
        # cKDTree's periodic box needs every coordinate inside it: y shifted and not wrapped
        pts[:, 1] -= lo[1] - 10 * dp
        box = [periodicX, (hi[1] - lo[1]) + 40 * dp]
    tree = cKDTree(pts, boxsize=box)
    iso = isolated(tree, pts, phase, dp)
    gx, gy = np.meshgrid(np.arange(lo[0] + dp, hi[0] - dp / 2, dp / 2), np.arange(lo[1] + dp, hi[1] - dp / 2, dp / 2))
    grid = np.column_stack([gx.ravel(), gy.ravel()])
    if periodicX:
        grid[:, 0] = np.mod(grid[:, 0] - lo[0], periodicX)
        grid[:, 1] -= lo[1] - 10 * dp
    dist, _ = tree.query(grid)
    voids = int((dist > dp).sum())
    pairs = tree.query_pairs(1.5 * dp, output_type="ndarray")
    unlike = int((phase[pairs[:, 0]] != phase[pairs[:, 1]]).sum()) if len(pairs) else 0
    near = np.empty(len(pts))
    nearOther = np.full(len(pts), np.inf)
    for k in np.unique(phase):
        m = phase == k
        if m.sum() > 1:
            d, _ = cKDTree(pts[m], boxsize=box).query(pts[m], k=2)
            near[m] = d[:, 1]
        if (~m).any():
            d, _ = cKDTree(pts[~m], boxsize=box).query(pts[m], k=1)
            nearOther[m] = d
    atInterface = nearOther < 2 * dp
    gapRatio = float(nearOther[atInterface].mean() / near[atInterface].mean()) if atInterface.any() else float("nan")
    return {"voids": voids, "gapRatio": gapRatio, "voidArea": voids * (dp / 2) ** 2, "isolatedShare": float(iso.mean()),
            "interfaceLength": unlike * dp / 3, "keep": ~iso, "keepMask": ~iso}


def drawParticles(fig, ax, x, heavy, dp, dpi=130):
    """The particles' phases, red heavy and blue light (nearestImage)."""
    red, blue = np.array([0.753, 0.224, 0.169]), np.array([0.180, 0.525, 0.757])
    nearestImage(fig, ax, x, np.where(np.asarray(heavy)[:, None], red, blue), dp, dpi)


def nearestImage(fig, ax, x, rgb, reach, dpi=130):
    """Points coloured rgb (one row each) as an image of the axes' pixels at
    the PNG's dpi, each pixel in the colour of its nearest point and white
    farther than reach from every point (a void), in an axes whose limits are
    already set. Markers drawn by scatter fall below a pixel at 200,000
    particles and leave white hairlines between them that are not in the flow."""
    fig.canvas.draw()
    bbox = ax.get_window_extent().transformed(fig.dpi_scale_trans.inverted())
    (x0, x1), (y0, y1) = ax.get_xlim(), ax.get_ylim()
    nx, ny = max(int(bbox.width * dpi), 2), max(int(bbox.height * dpi), 2)
    px = x0 + (np.arange(nx) + 0.5) * (x1 - x0) / nx
    py = y0 + (np.arange(ny) + 0.5) * (y1 - y0) / ny
    gx, gy = np.meshgrid(px, py)
    d, i = cKDTree(x[:, :2]).query(np.column_stack([gx.ravel(), gy.ravel()]), k=1)
    image = np.asarray(rgb, float)[i]
    image[d > reach] = 1.0
    ax.imshow(image.reshape(ny, nx, 3), origin="lower", extent=(x0, x1, y0, y1), interpolation="nearest",
              aspect=ax.get_aspect())


MODELS = ("standard", "multiphase", "multiphaseTangential")


def modelOrder(model):
    """Standard first, then the multiphase variants, then anything else."""
    return (MODELS.index(model) if model in MODELS else len(MODELS), model)


def lineStyle(model):
    return {"standard": "--", "multiphase": "-"}.get(model, ":")
