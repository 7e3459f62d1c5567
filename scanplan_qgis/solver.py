"""HiGHS (``scipy.optimize.milp``) under a hard deadline.

HiGHS checks its time limit between its own steps, and on big models one step (presolve,
the root LP) can run far past it: a 60 s limit took 190 s on the 30,000 m² floor. So the
solve runs in a forked child process that is stopped once the limit and a grace period
have passed; the caller then gets no solution and no bound, as if time had run out with
nothing found. Where fork is not available, HiGHS runs in-process with its own limit.
"""

from __future__ import annotations

import multiprocessing as mp
from dataclasses import dataclass

import numpy as np
from scipy.optimize import milp

GRACE = 2.0  # s past the limit before the child is stopped (HiGHS usually stops itself)


@dataclass
class Result:
    """milp's result, or a stopped solve's (status 1, nothing found)."""

    status: int = 1  # time limit
    x: np.ndarray | None = None
    fun: float | None = None
    mip_dual_bound: float | None = None
    message: str = "stopped at the time limit"


def _child(conn, args, kwargs) -> None:
    try:
        res = milp(*args, **kwargs)
        conn.send({k: res.get(k) for k in ("status", "x", "fun", "mip_dual_bound",
                                           "message")})
    except Exception as exc:  # the parent reports it as a failed solve
        conn.send({"status": 4, "x": None, "fun": None, "mip_dual_bound": None,
                   "message": f"{type(exc).__name__}: {exc}"})
    finally:
        conn.close()


def solve(*args, time_limit: float, **kwargs):
    """``milp(*args, **kwargs)`` with ``options["time_limit"] = time_limit``, stopped
    hard at ``time_limit + GRACE`` seconds."""
    options = dict(kwargs.pop("options", {}) or {})
    options["time_limit"] = float(time_limit)
    options.setdefault("disp", False)
    kwargs["options"] = options
    try:
        ctx = mp.get_context("fork")
    except ValueError:
        return milp(*args, **kwargs)
    recv, send = ctx.Pipe(duplex=False)
    proc = ctx.Process(target=_child, args=(send, args, kwargs), daemon=True)
    proc.start()
    send.close()
    try:
        if recv.poll(time_limit + GRACE):
            try:
                out = recv.recv()
            except EOFError:  # the child died (out of memory, a signal)
                return Result(status=4, message="the solver process died")
            return Result(**out)
        return Result()
    finally:
        recv.close()
        if proc.is_alive():
            proc.kill()
        proc.join()
