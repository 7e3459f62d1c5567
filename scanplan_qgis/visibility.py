"""Visibility by ray casting over the occupancy raster (paper 2.4), in numba.

The rule is the scanner's: rays leave the station at a fixed angular step, and each ray
marks the first sight-blocking element it hits and stops there; target elements that do
not block sight (open doors) are marked as the ray passes. A ray is tested against the
discretised element points in the cells it crosses, not against whole cells: a strict
cell-to-cell rule ("the line to the cell meets no other occupied cell") lets a wall's own
neighbouring cells hide it at grazing angles and at corners, while this rule agrees with
exact vector line of sight (see the tests). A target cell is seen when a ray hits one of
its points.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

# isort: off
from . import _numba  # noqa: F401  (sets NUMBA_CACHE_DIR before numba loads)

import numba  # noqa: E402
import numpy as np  # noqa: E402
from numba import prange  # noqa: E402
from scipy import ndimage, sparse  # noqa: E402
# isort: on

from .classes import CLASS_CODES  # noqa: E402
from .config import PlanConfig  # noqa: E402
from .discretise import Grid  # noqa: E402


@dataclass
class Visibility:
    matrix: sparse.csr_matrix  # bool, observers x target cells
    n_rays: int

    @property
    def coverable(self) -> np.ndarray:
        """Target cells seen from at least one observer."""
        return np.asarray(self.matrix.sum(axis=0)).ravel() > 0


@numba.njit(cache=True, nogil=True, inline="always")
def _dda_axis(o, d):
    """Amanatides-Woo set-up on one axis: cell, step, distance to the first boundary,
    distance between boundaries (all along the unit ray)."""
    i = int(math.floor(o))
    if d > 0:
        return i, 1, (i + 1 - o) / d, 1.0 / d
    if d < 0:
        return i, -1, (o - i) / -d, -1.0 / d
    return i, 0, 1e300, 1e300


@numba.njit(cache=True, nogil=True, inline="always")
def _dda_step(ix, iy, tmx, tmy, tdx, tdy, stepx, stepy):
    """One Amanatides-Woo step into the next cell: (ix, iy, tmx, tmy, entry distance)."""
    if tmx < tmy:
        return ix + stepx, iy, tmx + tdx, tmy, tmx
    return ix, iy + stepy, tmx, tmy + tdy, tmy


@numba.njit(cache=True, nogil=True, inline="always")
def _first_block(c, occ_ptr, occ_pts, px, py, pblock, ox, oy, dx, dy, rad):
    """Distance along the ray to the nearest sight-blocking disc of cell ``c`` it hits
    (1e300 when none)."""
    stop = 1e300
    for q in range(occ_ptr[c], occ_ptr[c + 1]):
        p = occ_pts[q]
        vx = px[p] - ox
        vy = py[p] - oy
        along = vx * dx + vy * dy
        if along > 0 and pblock[p] and along < stop and abs(vx * dy - vy * dx) <= rad:
            stop = along
    return stop


@numba.njit(cache=True, nogil=True, inline="always")
def _mark(c, occ_ptr, occ_pts, px, py, pcell, ox, oy, dx, dy, limit, radius, rad, half_gap,
          window, wx0, wy0, wsize, nx, out, cnt, pnx, pny, qual):
    """Mark the target cells of the points of cell ``c`` in the ray's beam, up to ``limit``
    along the ray and within range, that pass the quality criteria ``qual`` = (cosine of the
    largest incidence, minimum range in cells, spacing bound in cells: range / cos(incidence)
    at most this); a newly marked cell's flat index goes to out[cnt]."""
    for q in range(occ_ptr[c], occ_ptr[c + 1]):
        p = occ_pts[q]
        if pcell[p] < 0:
            continue
        vx = px[p] - ox
        vy = py[p] - oy
        along = vx * dx + vy * dy
        if along > 0 and along <= limit and vx * vx + vy * vy <= radius * radius and \
                abs(vx * dy - vy * dx) <= max(rad, half_gap * along):
            cos_inc = abs(dx * pnx[p] + dy * pny[p])
            if cos_inc < qual[0] or along < qual[1] or along > qual[2] * cos_inc:
                continue
            cell = pcell[p]
            cy = cell // nx
            w = (cy - wy0) * wsize + (cell - cy * nx - wx0)
            if not window[w]:
                window[w] = 1
                out[cnt[0]] = cell
                cnt[0] += 1


@numba.njit(cache=True, nogil=True)
def _cast_one(ox, oy, occ, clear, occ_ptr, occ_pts, px, py, pblock, pcell, radius, rad,
              n_rays, window, wx0, wy0, wsize, tindex, out, pnx, pny, qual):
    """Cast ``n_rays`` rays from (ox, oy) (cell units); write the seen target indices,
    ascending, into ``out``; return their number. ``window`` is a zeroed scratch array.

    Each element point is a disc of radius ``rad`` (half the sampling step, so the discs of
    a line touch and no ray slips through); ``occ`` lists, per cell, the discs overlapping
    it. A ray walks the cells (Amanatides-Woo), jumping through free space by the distance
    transform ``clear`` (cells to the nearest occupied cell); in each occupied cell it
    tests the discs and stops at the first sight-blocking one it hits. It marks the cells
    of the points in its beam (the angular sector up to the neighbouring rays, so the beams
    tile the view) up to one disc beyond that first hit: the surface the beam lands on.
    Points beyond ``radius`` are out of range.
    """
    ny, nx = occ.shape
    half_gap = math.pi / n_rays * 1.001  # half the angle between neighbouring rays
    cnt = np.zeros(1, dtype=np.int64)
    limit = radius + rad
    for k in range(n_rays):
        ang = 2.0 * math.pi * k / n_rays
        dx = math.cos(ang)
        dy = math.sin(ang)
        ix, stepx, tmx, tdx = _dda_axis(ox, dx)
        iy, stepy, tmy, tdy = _dda_axis(oy, dy)
        t = 0.0
        while t <= limit:
            if ix < 0 or iy < 0 or ix >= nx or iy >= ny:
                break
            c = occ[iy, ix]
            if c >= 0:
                stop = _first_block(c, occ_ptr, occ_pts, px, py, pblock, ox, oy, dx, dy, rad)
                if stop < 1e300:
                    # the surface the ray lands on may spread into the neighbouring cells:
                    # every point it marks lies within `reach` of the hit
                    hx, hy = ox + stop * dx, oy + stop * dy
                    reach = 2 * rad + max(rad, half_gap * stop) + 1e-6
                    for ny_ in range(max(int(math.floor(hy - reach)), 0),
                                     min(int(math.floor(hy + reach)) + 1, ny)):
                        for nx_ in range(max(int(math.floor(hx - reach)), 0),
                                         min(int(math.floor(hx + reach)) + 1, nx)):
                            cc = occ[ny_, nx_]
                            if cc >= 0:
                                _mark(cc, occ_ptr, occ_pts, px, py, pcell, ox, oy, dx, dy,
                                      stop + 2 * rad, radius, rad, half_gap, window, wx0,
                                      wy0, wsize, nx, out, cnt, pnx, pny, qual)
                    break
                _mark(c, occ_ptr, occ_pts, px, py, pcell, ox, oy, dx, dy, 1e300, radius,
                      rad, half_gap, window, wx0, wy0, wsize, nx, out, cnt, pnx, pny, qual)
            else:
                jump = clear[iy, ix] - 1.5  # stays clear of every occupied cell's area
                if jump > 2.0:
                    t = min(t + jump, limit + 1.0)
                    x, y = ox + t * dx, oy + t * dy
                    ix, stepx, tmx, tdx = _dda_axis(x, dx)
                    iy, stepy, tmy, tdy = _dda_axis(y, dy)
                    tmx += t
                    tmy += t
                    continue
            ix, iy, tmx, tmy, t = _dda_step(ix, iy, tmx, tmy, tdx, tdy, stepx, stepy)
    n = cnt[0]
    for k in range(n):
        cell = out[k]
        cy = cell // nx
        window[(cy - wy0) * wsize + (cell - cy * nx - wx0)] = 0
        out[k] = tindex[cy, cell - cy * nx]
    out[:n] = np.sort(out[:n])
    return n


@numba.njit(cache=True, parallel=True)
def _cast_chunk(obs, occ, clear, occ_ptr, occ_pts, px, py, pblock, pcell, radius, rad, n_rays,
                half, tindex, out, counts, n_blocks, pnx, pny, qual):
    wsize = 2 * half + 1
    n = obs.shape[0]
    n_blocks = max(1, min(n, n_blocks))
    for b in prange(n_blocks):  # one scratch window per block, reset after each use
        window = np.zeros(wsize * wsize, dtype=np.uint8)
        for i in range(b * n // n_blocks, (b + 1) * n // n_blocks):
            ox, oy = obs[i, 0], obs[i, 1]
            counts[i] = _cast_one(ox, oy, occ, clear, occ_ptr, occ_pts, px, py, pblock,
                                  pcell, radius, rad, n_rays, window,
                                  int(math.floor(ox)) - half, int(math.floor(oy)) - half,
                                  wsize, tindex, out[i], pnx, pny, qual)


@numba.njit(cache=True, parallel=True)
def _viewshed(obs, occ, occ_ptr, occ_pts, px, py, pblock, radius, rad, n_rays, out):
    """Mark in ``out[i]`` every cell a ray of observer i crosses within range, up to and
    including the cell where it lands on a sight-blocking element."""
    ny, nx = occ.shape
    for i in prange(obs.shape[0]):
        ox, oy = obs[i, 0], obs[i, 1]
        for k in range(n_rays):
            ang = 2.0 * math.pi * k / n_rays
            dx = math.cos(ang)
            dy = math.sin(ang)
            ix, stepx, tmx, tdx = _dda_axis(ox, dx)
            iy, stepy, tmy, tdy = _dda_axis(oy, dy)
            t = 0.0
            while t <= radius:
                if ix < 0 or iy < 0 or ix >= nx or iy >= ny:
                    break
                out[i, iy, ix] = 1
                c = occ[iy, ix]
                if c >= 0 and t > 0 and _first_block(c, occ_ptr, occ_pts, px, py, pblock,
                                                     ox, oy, dx, dy, rad) < 1e300:
                    break
                ix, iy, tmx, tmy, t = _dda_step(ix, iy, tmx, tmy, tdx, tdy, stepx, stepy)


def viewshed(grid: Grid, observers_xy: np.ndarray, config: PlanConfig) -> np.ndarray:
    """(n, rows, cols) uint8 rasters, rows from the bottom: 1 where observer i sees the
    cell (free floor or the element surface it lands on), 0 elsewhere."""
    sc = _scene(grid, config, 0)
    obs = np.column_stack(((observers_xy[:, 0] - grid.x0) / grid.res,
                           (observers_xy[:, 1] - grid.y0) / grid.res)).astype(np.float64)
    out = np.zeros((len(obs), *grid.shape), dtype=np.uint8)
    _viewshed(obs, sc.occ, sc.occ_ptr, sc.occ_pts, sc.px, sc.py, sc.pblock,
              config.max_range / grid.res, sc.rad, n_rays_for(config), out)
    return out


def quality_bounds(config: PlanConfig, res: float) -> np.ndarray:
    """The kernel's quality criteria: (cos of the largest incidence, minimum range in cells,
    spacing bound in cells: a point counts when range / cos(incidence) is at most this)."""
    spacing = np.inf
    if config.max_spacing is not None and config.angular_step is not None:
        spacing = config.max_spacing / (math.radians(config.angular_step) * res)
    return np.array([math.cos(math.radians(config.max_incidence)) - 1e-12,
                     config.min_range / res, min(spacing, 1e300)])


def n_rays_for(config: PlanConfig) -> int:
    """Rays per station so that neighbouring rays are ``ray_spacing`` cells apart at range."""
    radius = config.max_range / config.resolution
    return max(64, int(math.ceil(2 * math.pi * radius / config.ray_spacing)))


@dataclass
class _Scene:
    """The discs of the element points, indexed by the cells they overlap (padded raster)."""

    occ: np.ndarray  # int32 raster: row of occ_ptr for each cell, -1 for no disc
    clear: np.ndarray  # float32 raster: distance in cells to the nearest occupied cell
    occ_ptr: np.ndarray
    occ_pts: np.ndarray  # point index of each (cell, disc) entry, grouped by cell
    px: np.ndarray
    py: np.ndarray
    pblock: np.ndarray  # uint8: the point blocks sight
    pcell: np.ndarray  # int64 flat index (padded raster) of the point's own target cell, or -1
    pnx: np.ndarray  # unit normal of the element's outline at each point
    pny: np.ndarray
    tindex: np.ndarray  # padded target index raster
    rad: float


@numba.njit(cache=True, nogil=True)
def _disc_index(px, py, own, rad, ny, nx):
    """Which discs lie in which cell: each disc goes into its own cell and every cell its
    bounding box touches (at most 4 more). Returns the cell -> group raster (-1: none),
    and per group (in cell order) its points, in point order (a counting sort)."""
    n = len(px)
    count = np.zeros(ny * nx, dtype=np.int64)
    mine = np.empty(5, dtype=np.int64)
    for pass_ in range(2):
        if pass_ == 1:
            occ = np.full(ny * nx, -1, dtype=np.int32)
            groups = 0
            for c in range(ny * nx):
                if count[c] > 0:
                    occ[c] = groups
                    groups += 1
            ptr = np.zeros(groups + 1, dtype=np.int64)
            for c in range(ny * nx):
                if occ[c] >= 0:
                    ptr[occ[c] + 1] = count[c]
            for g in range(groups):
                ptr[g + 1] += ptr[g]
            fill = ptr[:-1].copy()
            pts = np.empty(ptr[-1], dtype=np.int64)
        for i in range(n):
            k = 0
            mine[k] = own[i]
            k += 1
            for ddx in (-rad, rad):
                for ddy in (-rad, rad):
                    c = int(np.floor(py[i] + ddy)) * nx + int(np.floor(px[i] + ddx))
                    new = True
                    for j in range(k):
                        if mine[j] == c:
                            new = False
                    if new:
                        mine[k] = c
                        k += 1
            for j in range(k):
                if pass_ == 0:
                    count[mine[j]] += 1
                else:
                    g = occ[mine[j]]
                    pts[fill[g]] = i
                    fill[g] += 1
    return occ.reshape(ny, nx), ptr, pts


def _scene(grid: Grid, config: PlanConfig, pad: int) -> _Scene:
    ny, nx = grid.shape[0] + 2 * pad, grid.shape[1] + 2 * pad
    tindex = np.pad(grid.target_index, pad, constant_values=-1)
    block_codes = [CLASS_CODES[c] for c in config.effective_sight_obstacles()]
    target_codes = [CLASS_CODES[c] for c in config.targets]
    blocks = np.isin(grid.point_class, block_codes)
    keep = blocks | np.isin(grid.point_class, target_codes)
    px = (grid.points[keep, 0] - grid.x0) / grid.res + pad
    py = (grid.points[keep, 1] - grid.y0) / grid.res + pad
    pblock = blocks[keep].astype(np.uint8)
    # the point's own cell as discretise assigned it, in the padded raster
    row, col = np.divmod(grid.point_cell[keep], grid.shape[1])
    own = (row + pad) * nx + (col + pad)
    pcell = np.where(tindex.ravel()[own] >= 0, own, -1)
    rad = 0.5 * config.step / grid.res * 1.001
    occ, occ_ptr, occ_pts = _disc_index(px, py, own, rad, ny, nx)
    occ = occ.reshape(ny, nx)
    # chessboard distance: a lower bound of the Euclidean one (safe jumps), 8x cheaper
    clear = ndimage.distance_transform_cdt(occ < 0, metric="chessboard").astype(np.float32) \
        if (occ >= 0).any() \
        else np.full((ny, nx), np.float32(1e6))
    return _Scene(occ=occ, clear=clear, occ_ptr=occ_ptr,
                  occ_pts=occ_pts, px=px, py=py, pblock=pblock,
                  pnx=grid.point_normal[keep, 0].copy(), pny=grid.point_normal[keep, 1].copy(),
                  pcell=pcell, tindex=tindex, rad=rad)


def visibility(grid: Grid, observers_xy: np.ndarray, config: PlanConfig,
               progress=None) -> Visibility:
    """Sparse observers x target-cells visibility within the scanner's range."""
    obs = np.column_stack(((observers_xy[:, 0] - grid.x0) / grid.res,
                           (observers_xy[:, 1] - grid.y0) / grid.res)).astype(np.float64)
    radius = config.max_range / grid.res
    n_rays = n_rays_for(config)
    half = int(math.ceil(radius)) + 2
    # pad so that every observer's window lies inside the rasters
    sc = _scene(grid, config, half)
    tindex = sc.tindex
    obs_p = obs + half
    # an upper bound of targets per observer: target cells inside its window
    integral = np.pad((tindex >= 0).astype(np.int64).cumsum(0).cumsum(1), ((1, 0), (1, 0)))
    cx = np.floor(obs_p[:, 0]).astype(np.int64)
    cy = np.floor(obs_p[:, 1]).astype(np.int64)
    y0, y1 = np.clip(cy - half, 0, tindex.shape[0]), np.clip(cy + half + 1, 0, tindex.shape[0])
    x0, x1 = np.clip(cx - half, 0, tindex.shape[1]), np.clip(cx + half + 1, 0, tindex.shape[1])
    caps = integral[y1, x1] - integral[y0, x1] - integral[y1, x0] + integral[y0, x0]
    cap = int(max(1, caps.max(initial=1)))
    chunk = int(max(1, min(len(obs), (64 << 20) // (4 * cap), 4096)))

    indptr = np.zeros(len(obs) + 1, dtype=np.int64)
    parts = []
    for start in range(0, len(obs), chunk):
        sl = slice(start, min(len(obs), start + chunk))
        out = np.empty((sl.stop - sl.start, cap), dtype=np.int32)
        counts = np.zeros(sl.stop - sl.start, dtype=np.int64)
        _cast_chunk(obs_p[sl], sc.occ, sc.clear, sc.occ_ptr, sc.occ_pts, sc.px, sc.py, sc.pblock,
                    sc.pcell, radius, sc.rad, n_rays, half, tindex, out, counts,
                    8 * numba.get_num_threads(), sc.pnx, sc.pny, quality_bounds(config, grid.res))
        for row, c in zip(out, counts, strict=True):
            parts.append(row[:c].copy())
        indptr[sl.start + 1:sl.stop + 1] = counts
        if progress:
            progress(sl.stop / len(obs), f"{sl.stop}/{len(obs)} stations")
    indptr = np.cumsum(indptr)
    indices = np.concatenate(parts) if parts else np.zeros(0, dtype=np.int32)
    data = np.ones(len(indices), dtype=bool)
    matrix = sparse.csr_matrix((data, indices, indptr), shape=(len(obs), grid.n_targets))
    return Visibility(matrix=matrix, n_rays=n_rays)


@numba.njit(cache=True, nogil=True)
def segment_clear(free, ax, ay, bx, by):
    """True when every cell the segment a-b crosses (coordinates in cell units) is free.

    Exact cell traversal of the segment (Amanatides-Woo); the same cells are crossed from
    either end, so sight between two points is symmetric.
    """
    ny, nx = free.shape
    ix, iy = int(math.floor(ax)), int(math.floor(ay))
    jx, jy = int(math.floor(bx)), int(math.floor(by))
    dx, dy = bx - ax, by - ay
    n = abs(jx - ix) + abs(jy - iy)
    stepx = 1 if dx > 0 else -1
    stepy = 1 if dy > 0 else -1
    tdx = abs(1.0 / dx) if dx != 0 else 1e300
    tdy = abs(1.0 / dy) if dy != 0 else 1e300
    if dx > 0:
        tmx = (ix + 1 - ax) * tdx
    elif dx < 0:
        tmx = (ax - ix) * tdx
    else:
        tmx = 1e300
    if dy > 0:
        tmy = (iy + 1 - ay) * tdy
    elif dy < 0:
        tmy = (ay - iy) * tdy
    else:
        tmy = 1e300
    for _ in range(n + 1):
        if ix < 0 or iy < 0 or ix >= nx or iy >= ny or not free[iy, ix]:
            return False
        if ix == jx and iy == jy:
            return True
        if abs(tmx - tmy) < 1e-12:  # through a corner: both neighbours must be free
            if (0 <= ix + stepx < nx and not free[iy, ix + stepx]) or (
                    0 <= iy + stepy < ny and not free[iy + stepy, ix]):
                return False
            tmx += tdx
            tmy += tdy
            ix += stepx
            iy += stepy
        elif tmx < tmy:
            tmx += tdx
            ix += stepx
        else:
            tmy += tdy
            iy += stepy
    return ix == jx and iy == jy and free[iy, ix]
