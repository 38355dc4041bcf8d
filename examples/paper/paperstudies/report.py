"""out/paper/REPORT.md: figure by figure, the paper's stated numbers beside ours, and each of its
trend statements and conclusions as a row (holds / does not hold here / not evaluated, with our
numbers and, where we differ, why). Nothing here feeds back into a run."""
from __future__ import annotations

import math
import time

import numpy as np

from . import analysis, figures, paper, studies

HOLDS, FAILS, NOT = "holds", "does not hold here", "not evaluated"
PAPER_PEAK_RISE_K = 63.6 - 40.0  # Fig. 9 colour bar: 63.6 degC from the 40 degC start


def _e(data, fig):
    return [e for e in data.get(fig, []) if e.get("summary")]


def _s(e, k):
    return e["summary"].get(k)


def _base(data):
    for fig in ("fig9", "fig10", "fig11", "fig8"):
        for e in _e(data, fig):
            if e["label"] in ("Table 5", "thermal"):
                return e
    return None


#: Relative difference below which two of our numbers count as equal (the model's coupling
#: tolerances are 1e-6; a trend must show above that).
SAME = 1e-4


def _gt(a, b):
    """a > b by more than SAME relative to the larger magnitude."""
    return a - b > SAME * max(abs(a), abs(b), 1e-300)


def _mono(ys, increasing):
    ys = [y for y in ys]
    if any(y is None for y in ys) or len(ys) < 2:
        return None
    pairs = list(zip(ys, ys[1:]))
    return all(_gt(b, a) for a, b in pairs) if increasing else all(_gt(a, b) for a, b in pairs)


def _fmt(x, scale=1.0, unit="", nd=3):
    if x is None:
        return "n/a"
    return f"{x * scale:.{nd}g}{(' ' + unit) if unit else ''}"


def _mean_over(e, col, t_end=None):
    s = e["series"]
    t = s["time"].to_numpy()
    y = s[col].to_numpy()
    if t_end is not None:
        m = t <= t_end + 1e-12
        t, y = t[m], y[m]
    return float(np.trapezoid(y, t) / (t[-1] - t[0])) if t[-1] > t[0] else float(y[0])


def _at(e, col, t0):
    s = e["series"]
    t = s["time"].to_numpy()
    if t0 > t[-1] + 1e-12:
        return None
    return float(np.interp(t0, t, s[col].to_numpy()))


class Ctx:
    """Numbers the 'why' texts share, from the Table 5 base run."""

    def __init__(self, data):
        self.base = _base(data)
        self.why_heat = "the base Table 5 run is missing"
        if self.base:
            b = self.base
            cap = analysis.shell_heat_capacity(b["spec"]["params"])
            self.why_heat = (
                f"our peak temperature rise is {_fmt(_s(b, 'temperature_rise_K'), nd=3)} K against the paper's "
                f"~{PAPER_PEAK_RISE_K:.1f} K: the friction work up to lift-off is "
                f"{_fmt(_s(b, 'friction_work_to_lift_off_J'), nd=2)} J here, while the shell alone needs "
                f"{cap:.2f} J/K x {PAPER_PEAK_RISE_K:.1f} K = {cap * PAPER_PEAK_RISE_K:.0f} J for the paper's rise "
                "(README, 'Known differences from the paper'); differences between our cases are then "
                "fractions of a kelvin and follow the friction work")
        self.why_contact = ("the asperity contact law is Greenwood-Tripp with the model's default asperity "
                            "parameters, not the paper's (unpublished) Lee-Ren fit, and the thermal growth that "
                            "the paper credits for its contact effects is ~30 times smaller here")


def _by_label(entries, label):
    for e in entries:
        if e["label"] == label:
            return e
    return None


def _sorted(entries, key):
    return sorted(entries, key=key)


# ---- checkers: (verdict, our numbers, why) -------------------------------------------------

def thermal_more_contact(data, c):
    es = _e(data, "fig8")
    th, iso = _by_label(es, "thermal"), _by_label(es, "isothermal")
    if not (th and iso):
        return NOT, "", ""
    a, b = _mean_over(th, "contact_force"), _mean_over(iso, "contact_force")
    ok = _gt(a, b)
    nums = f"time-mean contact force: thermal {a:.6g} N, isothermal {b:.6g} N"
    return (HOLDS if ok else FAILS), nums, ("" if ok else c.why_contact)


def thermal_less_eccentric(data, c):
    es = _e(data, "fig8")
    th, iso = _by_label(es, "thermal"), _by_label(es, "isothermal")
    if not (th and iso):
        return NOT, "", ""
    a, b = _mean_over(th, "eccentricity_ratio"), _mean_over(iso, "eccentricity_ratio")
    ok = _gt(b, a)
    return (HOLDS if ok else FAILS), f"time-mean eccentricity ratio: thermal {a:.7f}, isothermal {b:.7f}", (
        "" if ok else c.why_heat)


def temperature_rises_then_falls(data, c):
    b = c.base
    if not b:
        return NOT, "", ""
    tp, tl = _s(b, "peak_temperature_time_s"), _s(b, "lift_off_contact_s")
    t_end = b["spec"]["duration"]
    T_end = b["series"]["max_temperature"].iloc[-1] - 273.15
    ok = tp < 0.9 * t_end and T_end < _s(b, "peak_temperature_C")
    nums = (f"peak {_fmt(_s(b, 'peak_temperature_C'), unit='degC', nd=4)} at {_fmt(tp, 1e3, 'ms')}; "
            f"{T_end:.4g} degC at the end ({_fmt(t_end, 1e3, 'ms')}); lift-off (contact) {_fmt(tl, 1e3, 'ms')}")
    return (HOLDS if ok else FAILS), nums, ("" if ok else c.why_heat)


def thin_film_early(data, c):
    b = c.base
    if not b:
        return NOT, "", ""
    s = b["series"]
    h = s.loc[s["time"] <= 0.006 + 1e-12, "min_film_thickness"].max()
    ok = h < 0.5e-6
    return (HOLDS if ok else FAILS), f"largest h_min up to 6 ms: {h * 1e6:.3g} um (negative: asperity interference)", ""


def _prof(e, field, t, axis="theta"):
    return figures.profile(e, field, t, axis)


def hot_spot_at_bottom(data, c):
    b = c.base
    if not b or b.get("profiles") is None:
        return NOT, "profiles not recorded", ""
    angs, spreads = [], {}
    for t in (0.001, 0.006):
        y = _prof(b, "temperature", t)
        if y is None:
            return NOT, f"no profile at {t * 1e3:g} ms (run shorter, or an FMU without profile outputs)", ""
        angs.append(math.degrees(figures.THETA[int(np.argmax(y))]))
    for t in (0.024, 0.073):
        y = _prof(b, "temperature", t)
        spreads[t] = None if y is None else float(y.max() - y.min())
    bottom = all(225.0 <= a <= 315.0 for a in angs)
    uniform = None if None in spreads.values() else spreads[0.073] < spreads[0.024]
    ok = bottom and (uniform is not False)
    nums = (f"hottest mid-plane point at {angs[0]:.0f} and {angs[1]:.0f} deg at 1 and 6 ms (bottom = 270 deg); "
            f"circumferential spread {_fmt(spreads[0.024], nd=3)} K at 24 ms, {_fmt(spreads[0.073], nd=3)} K at 73 ms")
    return (HOLDS if ok else FAILS), nums, ("" if ok else c.why_heat)


def _contact_points(e, t, thr=0.1e6):
    y = _prof(e, "contact_pressure", t)
    return None if y is None else int(np.sum(y > thr))


def contact_area_shrinks(data, c):
    b = c.base
    if not b or b.get("profiles") is None:
        return NOT, "profiles not recorded", ""
    n = [_contact_points(b, t) for t in studies.FIG10_TIMES]
    if None in n:
        return NOT, "no profiles at all Fig. 10 times (run shorter than 70 ms?)", ""
    ok = all(x >= y for x, y in zip(n, n[1:])) and n[-1] < n[0]
    nums = "mid-plane points (of 72, 5 deg apart) with p_c > 0.1 MPa at " + ", ".join(
        f"{t * 1e3:g} ms: {k}" for t, k in zip(studies.FIG10_TIMES, n))
    why = ""
    if not ok:
        i = int(np.argmax(n))
        why = (f"the contact zone first widens (to {n[i]} points at {studies.FIG10_TIMES[i] * 1e3:g} ms) while "
               "the journal rolls up in the direction of rotation and the film starts to carry load, and only "
               "then shrinks; at 5 deg resolution a change of one point is within the profile's sampling")
    return (HOLDS if ok else FAILS), nums, why


def contact_moves_with_rotation(data, c):
    b = c.base
    if not b or b.get("profiles") is None:
        return NOT, "profiles not recorded", ""
    angs = []
    for t in studies.FIG10_TIMES:
        y = _prof(b, "contact_pressure", t)
        if y is None:
            return NOT, "no profiles at all Fig. 10 times (run shorter than 70 ms?)", ""
        if y.max() > 0.1e6:
            angs.append((t, math.degrees(figures.THETA[int(np.argmax(y))])))
    if len(angs) < 2:
        return NOT, "contact at fewer than two of the Fig. 10 times", ""
    a = [x for _, x in angs]
    ok = all(y >= x for x, y in zip(a, a[1:])) and a[-1] > a[0]
    nums = "angle of the largest mid-plane contact pressure: " + ", ".join(f"{t * 1e3:g} ms: {x:.0f} deg" for t, x in angs)
    return (HOLDS if ok else FAILS), nums, ("" if ok else "the mid-plane profile has 5 deg resolution; " + c.why_contact)


def edge_contact_48ms(data, c):
    b = c.base
    if not b or b.get("profiles") is None:
        return NOT, "profiles not recorded", ""
    y = _prof(b, "contact_pressure", 0.048, "z")
    if y is None:
        return NOT, "run shorter than 48 ms", ""
    edge, mid = max(y[1], y[-2]), y[len(y) // 2]
    ok = edge > mid
    nums = f"p_c at 48 ms along z: near the edges {edge * 1e-6:.3g} MPa, mid-plane {mid * 1e-6:.3g} MPa"
    return (HOLDS if ok else FAILS), nums, ("" if ok else c.why_contact)


def expansion_peaks_early(data, c):
    b = c.base
    if not b:
        return NOT, "", ""
    tp = _s(b, "peak_thermal_expansion_time_s")
    end = b["series"]["max_thermal_expansion"].iloc[-1]
    falls = _gt(_s(b, "peak_thermal_expansion_m"), end)
    at_24 = abs(tp - 0.024) <= 0.25 * 0.024
    ok = falls and at_24
    nums = (f"peak {_fmt(_s(b, 'peak_thermal_expansion_m'), 1e6, 'um')} at {_fmt(tp, 1e3, 'ms')} "
            f"('at 24 ms' taken as within 25 %), {end * 1e6:.3g} um at the end")
    why = ""
    if not ok:
        why = (f"it peaks at {tp * 1e3:.3g} ms, after the temperature peak at "
               f"{_s(b, 'peak_temperature_time_s') * 1e3:.3g} ms: the bore growth integrates the heat "
               "conducted into the 2 mm shell, which lags the surface temperature; " + c.why_heat)
    return (HOLDS if ok else FAILS), nums, why


def fluid_up_contact_down(data, c):
    b = c.base
    if not b:
        return NOT, "", ""
    ts = [t for t in studies.FIG10_TIMES if t <= b["spec"]["duration"]]
    pf = [_at(b, "max_fluid_pressure", t) for t in ts]
    pc = [_at(b, "max_contact_pressure", t) for t in ts]
    r = float(np.corrcoef(pf, pc)[0, 1]) if len(ts) > 2 else None
    ok = r is not None and r < 0
    nums = "max fluid / contact pressure [MPa] at " + ", ".join(
        f"{t * 1e3:g} ms: {a * 1e-6:.3g}/{b_ * 1e-6:.3g}" for t, a, b_ in zip(ts, pf, pc)) + f"; correlation {_fmt(r)}"
    return (HOLDS if ok else FAILS), nums, ""


def _ta(data):
    return _sorted(_e(data, "fig12"), lambda e: e["spec"]["ramp"])


def short_ta_hotter(data, c):
    es = _ta(data)
    if len(es) < 2:
        return NOT, "", ""
    T = [_s(e, "peak_temperature_C") for e in es]
    X = [_s(e, "peak_thermal_expansion_m") for e in es]
    ok = _mono(T, False) and _mono(X, False)
    nums = "t_a " + ", ".join(f"{e['spec']['ramp']:g} s: {t:.4g} degC / {x * 1e9:.3g} nm" for e, t, x in zip(es, T, X))
    return (HOLDS if ok else FAILS), nums, ("" if ok else c.why_heat)


def short_ta_lift(data, c):
    es = _ta(data)
    if len(es) < 2:
        return NOT, "", ""
    t = [_s(e, "lift_off_contact_s") for e in es]
    r = [_s(e, "lift_off_contact_rpm") for e in es]
    ok = _mono(t, True) and _mono(r, False)
    nums = "lift-off (contact < 1 %): " + ", ".join(
        f"t_a {e['spec']['ramp']:g} s: {_fmt(a, 1e3, 'ms')} / {_fmt(b, 1, 'rpm', 4)}" for e, a, b in zip(es, t, r))
    return (HOLDS if ok else (NOT if None in t else FAILS)), nums, ("" if ok else "no lift-off within a run" if None in t else c.why_contact)


def short_ta_less_contact(data, c):
    es = _ta(data)
    if len(es) < 2:
        return NOT, "", ""
    f = [_s(e, "mean_contact_force_before_lift_off_N") for e in es]
    ok = _mono(f, True)
    nums = "mean contact force before lift-off: " + ", ".join(f"t_a {e['spec']['ramp']:g} s: {x:.1f} N" for e, x in zip(es, f))
    return (HOLDS if ok else FAILS), nums, ("" if ok else c.why_contact)


def short_ta_less_eccentric(data, c):
    es = _ta(data)
    if len(es) < 2:
        return NOT, "", ""
    t_end = min(e["spec"]["duration"] for e in es)
    m = [_mean_over(e, "eccentricity_ratio", t_end) for e in es]
    ok = _mono(m, True)
    nums = f"mean eccentricity ratio over 0-{t_end * 1e3:g} ms: " + ", ".join(
        f"t_a {e['spec']['ramp']:g} s: {x:.4f}" for e, x in zip(es, m))
    return (HOLDS if ok else FAILS), nums, ""


def same_lift_pressure(data, c):
    es = _ta(data)
    p = [_s(e, "fluid_pressure_at_lift_off_Pa") for e in es]
    if len(es) < 2 or None in p:
        return NOT, "no lift-off in some run", ""
    spread = (max(p) - min(p)) / np.mean(p)
    ok = spread < 0.15
    nums = "max fluid pressure at lift-off: " + ", ".join(f"t_a {e['spec']['ramp']:g} s: {x * 1e-6:.3g} MPa" for e, x in zip(es, p)) + f" (spread {spread:.0%}; 'about the same' taken as < 15 %)"
    return (HOLDS if ok else FAILS), nums, ""


def _grid(data, fig, row, col):
    """{row value: [entries sorted by col value]}"""
    g = {}
    for e in _e(data, fig):
        g.setdefault(row(e), []).append(e)
    return {k: sorted(v, key=col) for k, v in sorted(g.items())}


def _C(e):
    return e["spec"]["params"].get("bearing.clearance", 40e-6)


def map_temperature(data, c):
    by_ta = _grid(data, "fig13", lambda e: e["spec"]["ramp"], _C)
    by_c = _grid(data, "fig13", _C, lambda e: e["spec"]["ramp"])
    if len(by_ta) < 2 or len(by_c) < 2:
        return NOT, "", ""
    down_c = all(_mono([_s(e, "peak_temperature_C") for e in v], False) for v in by_ta.values())
    down_ta = all(_mono([_s(e, "peak_temperature_C") for e in v], False) for v in by_c.values())
    spread_c = np.mean([np.ptp([_s(e, "peak_temperature_C") for e in v]) for v in by_ta.values()])
    spread_ta = np.mean([np.ptp([_s(e, "peak_temperature_C") for e in v]) for v in by_c.values()])
    ok = down_c and down_ta and spread_c < spread_ta
    nums = (f"peak temperature falls with t_a at every C: {down_ta}; with C at every t_a: {down_c}; mean spread "
            f"over C {spread_c:.3g} K vs over t_a {spread_ta:.3g} K")
    return (HOLDS if ok else FAILS), nums, ("" if ok else c.why_heat)


def map_lift_speed(data, c):
    by_ta = _grid(data, "fig13", lambda e: e["spec"]["ramp"], _C)
    by_c = _grid(data, "fig13", _C, lambda e: e["spec"]["ramp"])
    if len(by_ta) < 2:
        return NOT, "", ""
    up_c = [_mono([_s(e, "lift_off_contact_rpm") for e in v], True) for v in by_ta.values()]
    down_ta = [_mono([_s(e, "lift_off_contact_rpm") for e in v], False) for v in by_c.values()]
    if None in up_c + down_ta:
        return NOT, "no lift-off in some run", ""
    ok = all(up_c) and all(down_ta)
    nums = f"lift-off speed rises with C at every t_a: {all(up_c)}; falls with t_a at every C: {all(down_ta)}"
    return (HOLDS if ok else FAILS), nums, ("" if ok else c.why_contact)


def _by_c(data, fig="fig14"):
    return sorted(_e(data, fig), key=_C)


def _list(es, k, scale, unit, fmt=".4g"):
    return ", ".join(f"C {_C(e) * 1e6:g} um: {_s(e, k) * scale:{fmt}}{unit}" if _s(e, k) is not None else
                     f"C {_C(e) * 1e6:g} um: n/a" for e in es)


def clearance_cooler(data, c):
    es = _by_c(data)
    if len(es) < 2:
        return NOT, "", ""
    ok = _mono([_s(e, "peak_temperature_C") for e in es], False) and _mono(
        [_s(e, "peak_thermal_expansion_m") for e in es], False)
    return (HOLDS if ok else FAILS), "peak temperature " + _list(es, "peak_temperature_C", 1, " degC"), (
        "" if ok else c.why_heat)


def small_clearance_low_pressure(data, c):
    es = _by_c(data)
    if len(es) < 2:
        return NOT, "", ""
    ok = _mono([_s(e, "peak_fluid_pressure_Pa") for e in es], True) and _mono(
        [_s(e, "peak_contact_pressure_Pa") for e in es], True)
    return (HOLDS if ok else FAILS), ("peak fluid pressure " + _list(es, "peak_fluid_pressure_Pa", 1e-6, " MPa")
                                      + "; peak contact pressure " + _list(es, "peak_contact_pressure_Pa", 1e-6, " MPa")), (
        "" if ok else c.why_contact)


def small_clearance_early_lift(data, c):
    es = _by_c(data)
    t = [_s(e, "lift_off_contact_s") for e in es]
    if len(es) < 2 or None in t:
        return NOT, "no lift-off in some run", ""
    ok = _mono(t, True)
    return (HOLDS if ok else FAILS), "lift-off (contact) " + _list(es, "lift_off_contact_s", 1e3, " ms"), (
        "" if ok else c.why_contact)


def clearance_slight_contact(data, c):
    es = _by_c(data)
    if len(es) < 2:
        return NOT, "", ""
    f = [_s(e, "mean_contact_force_before_lift_off_N") for e in es]
    mu = [_mean_over(e, "friction_coefficient") for e in es]
    sf, sm = np.ptp(f) / np.mean(f), np.ptp(mu) / np.mean(mu)
    ok = sf < 0.25 and sm < 0.25
    nums = (f"mean contact force before lift-off {', '.join(f'{x:.0f} N' for x in f)} (spread {sf:.0%}); "
            f"time-mean friction coefficient spread {sm:.0%} ('slightly' taken as < 25 %)")
    return (HOLDS if ok else FAILS), nums, ("" if ok else c.why_contact)


def clearance_thinner_film(data, c):
    es = _by_c(data)
    if len(es) < 2:
        return NOT, "", ""
    h = [e["series"]["min_film_thickness"].iloc[-1] for e in es]
    ok = _mono(h, False)
    return (HOLDS if ok else FAILS), "h_min at the end of the run: " + ", ".join(
        f"C {_C(e) * 1e6:g} um: {x * 1e6:.3g} um" for e, x in zip(es, h)), ""


def load_less_clearance(data, c):
    by_c = _grid(data, "fig16", _C, lambda e: e["spec"]["load"])
    if not by_c or all(len(v) < 2 for v in by_c.values()):
        return NOT, "", ""
    a = all(_mono([_s(e, "min_effective_clearance_m") for e in v], False) for v in by_c.values())
    b = all(_mono([_s(e, "peak_temperature_C") for e in v], True) for v in by_c.values())
    ok = a and b
    return (HOLDS if ok else FAILS), f"min. effective clearance falls with load at every C: {a}; peak temperature rises with load at every C: {b}", (
        "" if ok else c.why_heat)


def pressure_sensitive_to_clearance(data, c):
    by_w = _grid(data, "fig16", lambda e: e["spec"]["load"], _C)
    if not by_w:
        return NOT, "", ""
    rel = []
    for v in by_w.values():
        for k in ("peak_fluid_pressure_Pa", "peak_contact_pressure_Pa"):
            y = [_s(e, k) for e in v]
            rel.append(np.ptp(y) / np.mean(y))
    ok = min(rel) > 0.25
    return (HOLDS if ok else FAILS), f"relative change over C of the peak fluid and contact pressures: {min(rel):.0%} to {max(rel):.0%} ('sensitive' taken as > 25 %)", ""


def _shells(data, fig="fig17"):
    return sorted(_e(data, fig), key=lambda e: e["spec"]["params"]["bearing.shell_thickness"])


def thin_shell_hotter(data, c):
    es = _shells(data)
    if len(es) < 2:
        return NOT, "", ""
    T = [_s(e, "peak_temperature_C") for e in es]
    X = [_s(e, "peak_thermal_expansion_m") for e in es]
    ok = _mono(T, False) and _mono(X, False)
    nums = ", ".join(f"{e['spec']['params']['bearing.shell_thickness'] * 1e3:g} mm: {t:.4g} degC / {x * 1e9:.3g} nm"
                     for e, t, x in zip(es, T, X))
    return (HOLDS if ok else FAILS), nums, ("" if ok else c.why_heat)


def _shell_grid(data):
    return _grid(data, "fig18", _C, lambda e: e["spec"]["params"]["bearing.shell_thickness"])


def thin_shell_less_clearance(data, c):
    g = _shell_grid(data)
    if not g:
        return NOT, "", ""
    ok = all(_mono([_s(e, "min_effective_clearance_m") for e in v], True) for v in g.values())
    return (HOLDS if ok else FAILS), f"min. effective clearance rises with shell thickness at every C: {ok}", (
        "" if ok else c.why_heat)


def thin_shell_more_pressure(data, c):
    g = _shell_grid(data)
    if not g:
        return NOT, "", ""
    a = all(_mono([_s(e, "peak_contact_pressure_Pa") for e in v], False) for v in g.values())
    b = all(_mono([_s(e, "peak_fluid_pressure_Pa") for e in v], False) for v in g.values())
    ok = a and b
    return (HOLDS if ok else FAILS), f"peak contact pressure falls with thickness at every C: {a}; peak fluid pressure: {b}", (
        "" if ok else c.why_contact)


def peak_before_lift(data, c):
    b = c.base
    if not b:
        return NOT, "", ""
    tp = _s(b, "peak_temperature_time_s")
    t1, t2 = _s(b, "lift_off_contact_s"), _s(b, "lift_off_lambda3_s")
    ok = all(t is None or tp < t for t in (t1, t2))
    nums = f"peak at {_fmt(tp, 1e3, 'ms')}; lift-off {_fmt(t1, 1e3, 'ms')} (contact < 1 %), {_fmt(t2, 1e3, 'ms')} (h_min >= 3 sigma)"
    return (HOLDS if ok else FAILS), nums, ("" if ok else c.why_heat)


def _combine(*results):
    vs = [r[0] for r in results]
    if NOT in vs:
        v = NOT
    elif all(x == HOLDS for x in vs):
        v = HOLDS
    else:
        v = FAILS
    return v, " | ".join(r[1] for r in results if r[1]), " ".join(sorted({r[2] for r in results if r[2]}))


def conclusion2(data, c):
    return _combine(short_ta_less_contact(data, c), short_ta_hotter(data, c), short_ta_lift(data, c))


def conclusion3(data, c):
    by_w = _grid(data, "fig16", lambda e: e["spec"]["load"], _C)
    if not by_w:
        return NOT, "", ""
    up = all(_mono([_s(e, "peak_contact_pressure_Pa") for e in v], True) for v in by_w.values())
    hotter = all(_mono([_s(e, "peak_temperature_C") for e in v], False) for v in by_w.values())
    all_e = _e(data, "fig16")
    worst = min(all_e, key=lambda e: _s(e, "min_effective_clearance_m"))
    corner = worst["spec"]["load"] == max(e["spec"]["load"] for e in all_e) and _C(worst) == min(_C(e) for e in all_e)
    ok = up and hotter and corner
    nums = (f"peak contact pressure rises with C at every load: {up}; peak temperature falls with C at every load: "
            f"{hotter}; smallest effective clearance {_s(worst, 'min_effective_clearance_m') * 1e6:.4g} um at "
            f"F = {worst['spec']['load']:g} N, C = {_C(worst) * 1e6:g} um")
    return (HOLDS if ok else FAILS), nums, ("" if ok else c.why_heat)


def conclusion4(data, c):
    r = [thin_shell_hotter(data, c), thin_shell_less_clearance(data, c)]
    es = _shells(data)
    if len(es) >= 2:
        early = [float(e["series"].loc[e["series"]["time"] <= 0.010 + 1e-12, "max_contact_pressure"].max()) for e in es]
        ok = _mono(early, False)
        r.append(((HOLDS if ok else FAILS), "peak contact pressure in the first 10 ms " + ", ".join(
            f"{e['spec']['params']['bearing.shell_thickness'] * 1e3:g} mm: {x * 1e-6:.4g} MPa" for e, x in zip(es, early)),
            "" if ok else c.why_contact))
    return _combine(*r)


CHECKERS = {name: fn for name, fn in globals().items() if callable(fn)}


# ---- stated numbers ---------------------------------------------------------------------------

def ours(name, data, c):
    b = c.base
    if name == "t_peak":
        return _fmt(_s(b, "peak_temperature_time_s"), 1e3, "ms") if b else "n/a"
    if name == "T_peak":
        return f"{_fmt(_s(b, 'peak_temperature_C'), unit='degC', nd=4)} (rise {_fmt(_s(b, 'temperature_rise_K'), unit='K')})" if b else "n/a"
    if name == "t_lift":
        return (f"{_fmt(_s(b, 'lift_off_contact_s'), 1e3, 'ms')} (contact < 1 % of load); "
                f"{_fmt(_s(b, 'lift_off_lambda3_s'), 1e3, 'ms')} (h_min >= 3 sigma)") if b else "n/a"
    if name == "rpm_lift":
        return (f"{_fmt(_s(b, 'lift_off_contact_rpm'), 1, 'rpm', 4)} (contact); "
                f"{_fmt(_s(b, 'lift_off_lambda3_rpm'), 1, 'rpm', 4)} (h_min >= 3 sigma)") if b else "n/a"
    if name == "h_early":
        return thin_film_early(data, c)[1] if b else "n/a"
    if name == "pc_times":
        if not b:
            return "n/a"
        return " / ".join(_fmt(_at(b, "max_contact_pressure", t), 1e-6, nd=3) for t in studies.FIG10_TIMES) + " MPa"
    if name == "exp_peak":
        return (f"{_fmt(_s(b, 'peak_thermal_expansion_m'), 1e6, 'um')} at "
                f"{_fmt(_s(b, 'peak_thermal_expansion_time_s'), 1e3, 'ms')}") if b else "n/a"
    if name == "p_lift_ta":
        es = _ta(data)
        return ", ".join(f"t_a {e['spec']['ramp']:g} s: {_fmt(_s(e, 'fluid_pressure_at_lift_off_Pa'), 1e-6, 'MPa')}"
                         for e in es) or "n/a"
    if name == "ceff_1400_10":
        for e in _e(data, "fig16"):
            if e["spec"]["load"] == 1400.0 and abs(_C(e) - 10e-6) < 1e-12:
                return _fmt(_s(e, "min_effective_clearance_m"), 1e6, "um", 5)
        return "n/a"
    if name == "T_prolss":
        es = _e(data, "fig5")
        return " / ".join(f"{_fmt(_s(e, 'peak_temperature_C'), unit='degC', nd=4)} after {e['spec']['duration']:g} s"
                          for e in es) or "n/a"
    if name == "t_contact_mokhtar":
        return " / ".join(
            f"{_fmt(_s(e, 'lift_off_contact_s'), 1e3, 'ms')} (contact < 1 % of load), "
            f"{_fmt(_s(e, 'lift_off_lambda3_s'), 1e3, 'ms')} (h_min >= 3 sigma)"
            for e in _e(data, "fig7")) or "n/a"
    if name == "T_kucinschi":
        # The paper's numbers are the maxima at 30 s and at 600 s: ours at those times where the
        # run reached them (the output series at its communication points), else the peak of the
        # shorter run.
        out = []
        for e in _e(data, "fig6"):
            t = e["series"]["time"].to_numpy()
            T = e["series"]["max_temperature"].to_numpy() - 273.15
            at = [(tt, x) for tt in (30.0, 600.0) if (x := analysis._at(t, T, tt)) is not None]
            if at:
                out.append(" / ".join(_fmt(x, unit="degC", nd=4) for _, x in at)
                           + " at " + " / ".join(f"{tt:g} s" for tt, _ in at))
            else:
                out.append(f"{_fmt(_s(e, 'peak_temperature_C'), unit='degC', nd=4)} after {e['spec']['duration']:g} s")
        return " / ".join(out) or "n/a"
    return "n/a"


def write(path, data, meta):
    """Writes REPORT.md. ``data``: fig -> entries; ``meta``: run information (command, grid, ...)."""
    c = Ctx(data)
    figs = [f for f in studies.FIGURES if f in data]
    L = ["# The paper's studies through the FMU: Xiang et al. (2020) beside JournalBearing", ""]
    L += [f"Generated {time.strftime('%Y-%m-%d %H:%M')} by `{meta['command']}`; grid **{meta['grid']}**; "
          f"{meta['n_runs']} runs ({meta['n_cached']} from the cache) on {meta['workers']}; FMU sha256 "
          f"`{meta['fmu_sha'][:16]}`. Every number of ours comes from the runs of this sweep "
          f"(`results.csv`, one row per run); nothing was tuned to match the paper.", ""]
    if meta.get("max_time"):
        L += [f"**Truncated sweep**: every run was cut at {meta['max_time'] * 1e3:g} ms of simulated time "
              "(smoke run): lift-off and late-time statements are then not evaluated or do not hold for "
              "that reason alone.", ""]
    if meta["grid"] != "default":
        L += [f"Grid `{meta['grid']}` is not the model's default (144 x 24, chosen by its convergence study): "
              "numbers carry the discretisation error of that grid.", ""]
    L += ["Lift-off is given by two stated criteria: the contact force below 1 % of the load (the criterion "
          "of the README and the CLI summary) and the full-film criterion h_min >= 3 sigma (film parameter "
          "Lambda = 3, sigma the combined RMS roughness). Statements with 'taken as' name the threshold used "
          "to turn a word of the paper ('about the same', 'slightly', 'sensitive') into a check; a trend "
          f"('larger', 'decreases') must show by more than {SAME:g} relative, above the model's 1e-6 "
          "coupling tolerances.", ""]
    L += ["Angles: theta counter-clockwise from +x (docs/model.md §1), the load straight down, so the bottom "
          "of the bearing is at 270 deg = 4.71 rad; the paper's distribution figures show the loaded zone near "
          "3 rad, their origin of theta is not stated.", ""]
    b = c.base
    if b:
        L += ["## Lift-off of the Table 5 start-up", "",
              "| quantity | paper | ours |", "|---|---|---|",
              f"| lift-off time | 73 ms | {ours('t_lift', data, c)} |",
              f"| lift-off speed | 730 rpm | {ours('rpm_lift', data, c)} |",
              f"| contact force at 73 ms | 0 (full film) | {_fmt(_s(b, 'contact_force_at_73ms_N'), 1, 'N', 4)} "
              f"({_fmt(_s(b, 'contact_force_at_73ms_N') and _s(b, 'contact_force_at_73ms_N') / b['spec']['load'], 100, '% of the load', 3)}) |",
              f"| h_min / sigma at 73 ms | >= 3 (full film) | {_fmt(_s(b, 'hmin_over_sigma_at_73ms'), nd=4)} |",
              f"| max. fluid pressure at lift-off (contact criterion) | ~30 MPa | {_fmt(_s(b, 'fluid_pressure_at_lift_off_Pa'), 1e-6, 'MPa')} |",
              ""]
    L += ["## Figure by figure", ""]
    for f in figs:
        L += [f"### {f.replace('fig', 'Fig. ')}", "", f"![{f}](figures/{f}.png)", ""]
        runs = data[f]
        failed = [e["label"] for e in runs if not e.get("summary")]
        trunc = [e for e in runs if e["spec"].get("truncated")]
        if failed:
            L += ["No result for: " + "; ".join(f"{x} ({e.get('error', '')})" for x, e in
                                               ((e["label"], e.get("meta", {})) for e in runs if not e.get("summary"))), ""]
        if trunc and f in ("fig5", "fig6", "fig7"):
            e = trunc[0]
            L += [f"The preset runs {load_duration(e)} s; this sweep simulated {e['spec']['duration']:g} s of it "
                  f"(`--full-verification` runs the whole). " + cost_line(trunc), ""]
        elif f in ("fig5", "fig6", "fig7") and _e(data, f):
            L += [f"Each run simulated its preset's whole duration. "
                  + cost_line(_e(data, f)), ""]
        if f in ("fig5", "fig6") and _e(data, f):
            L += ["Rise of the maximum temperature over the last 10 % of each run (the paper's values "
                  "are colour-bar maxima at its times; where a run ends still heating, the assumed run "
                  "length and speed of the preset weigh on the comparison): "
                  + "; ".join(f"{e['label']}: {_fmt(end_rate(e), unit='K/s')} at {e['spec']['duration']:g} s"
                              for e in _e(data, f)) + ".", ""]
        rows = [n for n in paper.NUMBERS if n[0] == f]
        if rows:
            L += ["| quantity | paper | where stated | ours |", "|---|---|---|---|"]
            L += [f"| {q} | {v} | {src} | {ours(g, data, c)} |" for _, q, v, src, g in rows]
            L += [""]
        st = [s for s in paper.STATEMENTS if s[1] == f and not s[0].startswith("4-")]
        if st:
            L += ["| # | paper | here | our numbers | why |", "|---|---|---|---|---|"]
            for sid, _, text, chk in st:
                v, nums, why = CHECKERS[chk](data, c)
                L += [f"| {sid} | {text} | **{v}** | {nums} | {why} |"]
            L += [""]
    L += ["## Conclusions (section 4) and trend statements (sections 3.2-3.5)", "",
          "| # | paper | here | our numbers | why |", "|---|---|---|---|---|"]
    for sid, f, text, chk in paper.STATEMENTS:
        if f not in data:
            L += [f"| {sid} | {text} | **{NOT}** | {f} not in this sweep | |"]
            continue
        v, nums, why = CHECKERS[chk](data, c)
        L += [f"| {sid} | {text} | **{v}** | {nums} | {why} |"]
    L += ["", "## Assumptions", "",
          "Where the paper leaves a study value out, this sweep chose:", ""]
    L += [f"- {k}: {v}" for k, v in studies.ASSUMED.items()]
    cases = sorted({e["spec"]["case"] for f in figs for e in data[f]})
    for case in cases:
        a = studies.load_case(case).get("assumed", {})
        if a:
            L += ["", f"Preset `{case}` (examples/paper/cases):", ""] + [f"- {k}: {v}" for k, v in a.items()]
    L += ["", "## Cost", "", cost_line([e for f in figs for e in data[f] if e.get("summary")]), ""]
    path.write_text("\n".join(L) + "\n")


def end_rate(e):
    """Mean rate of change of the maximum temperature over the last 10 % of a run [K/s]."""
    t = e["series"]["time"].to_numpy()
    T = e["series"]["max_temperature"].to_numpy()
    if len(t) < 2 or t[-1] <= t[0]:
        return None
    i = int(np.searchsorted(t, t[-1] - 0.1 * (t[-1] - t[0])))
    i = min(i, len(t) - 2)
    return float((T[-1] - T[i]) / (t[-1] - t[i]))


def load_duration(e):
    return studies.load_case(e["spec"]["case"])["run"]["duration"]


def cost_line(entries):
    rates, walls = {}, {}
    for e in entries:
        m = e.get("meta") or {}
        w, s = m.get("wall_time_s"), (e.get("summary") or {}).get("simulated_s")
        if w and s:
            rates.setdefault(e["spec"]["case"], []).append(w / s)
            walls.setdefault(e["spec"]["case"], []).append(w)
    if not rates:
        return ""
    parts = []
    for case, r in sorted(rates.items()):
        full = studies.load_case(case)["run"]["duration"]
        rate = float(np.median(r))
        part = f"{case}: {rate:.3g} s of wall time per simulated second on this grid"
        if any(e["spec"].get("truncated") for e in entries if e["spec"]["case"] == case):
            part += f" (the preset's {full:g} s would take about {rate * full / 3600:.2g} h per run)"
        else:
            part += f" ({float(np.median(walls[case])) / 60:.3g} min of wall time per run)"
        parts.append(part)
    return ("Measured (wall time of the worker, so it grows with whatever else the machine runs): "
            + "; ".join(parts) + ".")
