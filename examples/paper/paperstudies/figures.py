"""One PNG per paper figure (matplotlib, Agg), axes and units as in the paper: time in s,
temperatures in degC, pressures in MPa, lengths in um, angles in rad (circumferential
direction) or deg (attitude angle)."""
from __future__ import annotations

import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from . import studies  # noqa: E402

N_THETA, N_Z = 72, 17
THETA = np.arange(N_THETA) * 2 * math.pi / N_THETA          # rad
ZL = np.arange(N_Z) / (N_Z - 1)                              # z/L


def profile(entry, field, t, axis="theta"):
    """A field's profile of a run at time t (None if not recorded)."""
    p = entry.get("profiles")
    if p is None or len(p) == 0:
        return None
    rows = p[np.isclose(p["time"], t, atol=1e-9)]
    if len(rows) == 0:
        return None
    n = N_THETA if axis == "theta" else N_Z
    cols = [f"profile.{axis}.{field}[{i}]" for i in range(n)]
    if cols[0] not in rows:
        return None
    return rows.iloc[0][cols].to_numpy(dtype=float)


def ok(entries):
    return [e for e in entries if e.get("series") is not None and len(e["series"]) > 1]


def _series(ax, entries, col, scale=1.0, offset=0.0, ylabel="", style="-", suffix=""):
    for e in ok(entries):
        s = e["series"]
        ax.plot(s["time"], s[col] * scale + offset, style, label=e["label"] + suffix)
    ax.set_xlabel("Time(s)")
    ax.set_ylabel(ylabel)
    ax.grid(True, alpha=0.3)


def _orbit(ax, entries):
    for e in ok(entries):
        s = e["series"]
        ax.plot(np.degrees(s["attitude_angle"]), s["eccentricity_ratio"], label=e["label"])
    ax.set_xlabel("Attitude angle(Degree)")
    ax.set_ylabel("Eccentricity ratio")
    ax.grid(True, alpha=0.3)


def _note(fig, text):
    fig.text(0.01, 0.005, text, fontsize=7, color="0.35", ha="left", va="bottom")


def _finish(fig, path, title, entries):
    for a in fig.axes:
        try:
            a.ticklabel_format(axis="y", useOffset=False)
        except AttributeError:  # not a scalar axis
            pass
    failed = [e["label"] for e in entries if e not in ok(entries)]
    note = "JournalBearing FMU through FMPy; grid " + ", ".join(sorted({e["spec"]["grid"] for e in entries}))
    if any(e["spec"].get("truncated") for e in entries):
        note += "; simulated time truncated (see REPORT.md)"
    if failed:
        note += "; no result: " + "; ".join(failed)
    fig.suptitle(title, fontsize=10)
    _note(fig, note)
    fig.tight_layout(rect=(0, 0.03, 1, 0.95))
    fig.savefig(path, dpi=110)
    plt.close(fig)


def _profiles_at(ax, entry, field, times, scale, offset=0.0, axis="theta", ylabel=""):
    x = THETA if axis == "theta" else ZL
    any_ = False
    for t in times:
        y = profile(entry, field, t, axis)
        if y is not None:
            ax.plot(x, y * scale + offset, label=f"t={t * 1e3:g}ms")
            any_ = True
    ax.set_xlabel("Circumferential direction(rad)" if axis == "theta" else "Axial direction(z/L)")
    ax.set_ylabel(ylabel)
    ax.grid(True, alpha=0.3)
    if any_:
        ax.legend(fontsize=7)
    else:
        ax.text(0.5, 0.5, "no profiles recorded", transform=ax.transAxes, ha="center")


def fig_verification_temperature(entries, path, title, all_times=False):
    """Bore temperature around the mid-plane at the end of each run, or (``all_times``, as the
    paper's Fig. 6 shows its one bearing) at every profile time the run reached."""
    fig, ax = plt.subplots(1, 1, figsize=(7, 4.5))
    for e in ok(entries):
        t_end = e["spec"]["duration"]
        # The verification specs record a profile at their end (studies.spec, extra_profile_end).
        times = [t for t in e["spec"]["profiles_at"] if t <= t_end] if all_times else [t_end]
        for t in times:
            y = profile(e, "temperature", t)
            if y is not None:
                ax.plot(np.degrees(THETA), y - 273.15, label=f"{e['label']}, t={t:g}s")
    ax.set_xlabel("Circumferential direction(Degree)")
    ax.set_ylabel("Temperature(\u2103)")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    _finish(fig, path, title, entries)


def fig7(entries, path):
    fig, axs = plt.subplots(1, 2, figsize=(11, 4.5))
    for e in ok(entries):
        s = e["series"]
        c = e["spec"]["params"]["bearing.clearance"]
        axs[0].plot(s["journal.x"] / c, s["journal.y"] / c, label=e["label"])
        axs[1].plot(s["time"], s["contact_force"], label=e["label"])
    axs[0].set_xlabel("x/C")
    axs[0].set_ylabel("y/C")
    axs[0].set_aspect("equal", adjustable="datalim")
    axs[0].grid(True, alpha=0.3)
    axs[1].set_xlabel("Time(s)")
    axs[1].set_ylabel("Contact load(N)")
    axs[1].grid(True, alpha=0.3)
    _finish(fig, path, "Fig. 7: (a) journal axis orbit, (b) contact load (contact time), Mokhtar et al. bearing", entries)


def fig8(entries, path):
    fig, axs = plt.subplots(1, 2, figsize=(11, 4.5))
    _series(axs[0], entries, "contact_force", 1e-3, ylabel="Contact load(kN)")
    axs[0].legend()
    _orbit(axs[1], entries)
    axs[1].legend()
    _finish(fig, path, "Fig. 8: contact load and axis orbit, thermal vs isothermal model", entries)


def fig9(entries, path):
    e = entries[0]
    fig, axs = plt.subplots(2, 2, figsize=(12, 8.5))
    a = axs[0, 0]
    _series(a, [dict(e, label="Contact load")], "contact_force", ylabel="Contact load(N)")
    a2 = a.twinx()
    a3 = a.twinx()
    a3.spines["right"].set_position(("axes", 1.16))
    if ok([e]):
        s = e["series"]
        a2.plot(s["time"], s["max_temperature"] - 273.15, "r-", label="Maximum temperature")
        a3.plot(s["time"], s["max_fluid_pressure"] * 1e-6, "g--", label="Maximum fluid pressure")
    a2.set_ylabel("Temperature(\u2103)", color="r")
    a3.set_ylabel("Fluid pressure(MPa)", color="g")
    a.plot([], [], "r-", label="Maximum temperature")
    a.plot([], [], "g--", label="Maximum fluid pressure")
    a.legend(fontsize=7, loc="center right")
    b = axs[0, 1]
    _series(b, [e], "min_film_thickness", 1e6, ylabel="Minimum film thickness(\u00b5m)")
    b2 = b.twinx()
    if ok([e]):
        s = e["series"]
        b2.plot(s["time"], s["effective_clearance"] * 1e6, "r-", label="Effective radial clearance")
    b2.set_ylabel("Effective radial clearance(\u00b5m)")
    b2.legend(fontsize=7, loc="lower right")
    _profiles_at(axs[1, 0], e, "temperature", studies.FIG9_TIMES, 1.0, -273.15,
                 ylabel="Bore-surface temperature(\u2103), mid-plane")
    _profiles_at(axs[1, 1], e, "temperature", studies.FIG9_TIMES, 1.0, -273.15, axis="z",
                 ylabel="Bore-surface temperature(\u2103), column of max. temperature")
    _finish(fig, path, "Fig. 9: (a) contact load, max. temperature, max. fluid pressure; (b) min. film "
            "thickness, effective clearance; (c, d) temperature profiles", entries)


def fig10(entries, path):
    e = entries[0]
    fig, axs = plt.subplots(1, 2, figsize=(12, 4.5))
    _profiles_at(axs[0], e, "contact_pressure", studies.FIG10_TIMES, 1e-6,
                 ylabel="Contact pressure(MPa), mid-plane")
    b = axs[1]
    for field, lab in (("film_thickness", "Film thickness"), ("elastic_deformation", "Elastic deformation")):
        y = profile(e, field, 0.048, "z")
        if y is not None:
            b.plot(ZL, y * 1e6, label=lab + " (48 ms)")
    b.set_xlabel("Axial direction(z/L)")
    b.set_ylabel("(\u00b5m), column of max. pressure")
    b.grid(True, alpha=0.3)
    b.legend(fontsize=8)
    _finish(fig, path, "Fig. 10: (a) contact pressure during start-up; (b) film thickness and elastic "
            "deformation along z at 48 ms", entries)


def fig11(entries, path):
    e = entries[0]
    fig, axs = plt.subplots(1, 3, figsize=(15, 4.5))
    _profiles_at(axs[0], e, "thermal_expansion", studies.FIG10_TIMES, 1e6, ylabel="Thermal deformation(\u00b5m)")
    _profiles_at(axs[1], e, "fluid_pressure", studies.FIG10_TIMES, 1e-6, ylabel="Fluid pressure(MPa)")
    _profiles_at(axs[2], e, "contact_pressure", studies.FIG10_TIMES, 1e-6, ylabel="Contact pressure(MPa)")
    _finish(fig, path, "Fig. 11: circumferential (a) thermal deformation, (b) fluid pressure, (c) contact "
            "pressure (mid-plane)", entries)


def _five_panels(entries, path, title):
    fig, axs = plt.subplots(2, 3, figsize=(15, 8.5))
    _series(axs[0, 0], entries, "max_temperature", 1.0, -273.15, ylabel="Maximum temperature(\u2103)")
    _series(axs[0, 1], entries, "max_thermal_expansion", 1e6, ylabel="Maximum thermal deformation(\u00b5m)")
    _series(axs[0, 2], entries, "max_fluid_pressure", 1e-6, ylabel="Maximum fluid pressure(MPa)")
    _series(axs[1, 0], entries, "max_contact_pressure", 1e-6, ylabel="Maximum contact pressure(MPa)")
    _series(axs[1, 1], entries, "contact_force", ylabel="Contact load(N)")
    _orbit(axs[1, 2], entries)
    for a in axs.flat:
        a.legend(fontsize=7)
    _finish(fig, path, title, entries)


def _map(entries, path, title, groups, x_of, panels):
    """Summary numbers against the clearance, one line per group."""
    fig, axs = plt.subplots(1, len(panels), figsize=(5 * len(panels), 4.5))
    axs = np.atleast_1d(axs)
    for a, (key, scale, offset, ylabel) in zip(axs, panels):
        for g, members in groups.items():
            xs, ys = [], []
            for e in members:
                v = e.get("summary", {}).get(key)
                if v is not None:
                    xs.append(x_of(e))
                    ys.append(v * scale + offset)
            a.plot(xs, ys, "o-", label=g)
        a.set_xlabel("Radial clearance(mm)")
        a.set_ylabel(ylabel)
        a.grid(True, alpha=0.3)
        a.legend(fontsize=7)
    _finish(fig, path, title, entries)


def _group(entries, by):
    out = {}
    for e in entries:
        out.setdefault(by(e), []).append(e)
    return out


def clearance_mm(e):
    return e["spec"]["params"]["bearing.clearance"] * 1e3


def fig13(entries, path):
    g = _group(entries, lambda e: f"t_a = {e['spec']['ramp']:g} s")
    _map(entries, path, "Fig. 13: acceleration time x radial clearance", g, clearance_mm, [
        ("peak_temperature_C", 1.0, 0.0, "Maximum temperature(\u2103)"),
        ("lift_off_contact_rpm", 1.0, 0.0, "Lift-off speed(rpm), contact < 1 % of load"),
        ("lift_off_lambda3_rpm", 1.0, 0.0, "Lift-off speed(rpm), h_min >= 3 sigma"),
    ])


def fig15(entries, path):
    fig, axs = plt.subplots(1, 2, figsize=(12, 4.5))
    for field, a, lab in (("fluid_pressure", axs[0], "Fluid pressure(MPa)"),
                          ("contact_pressure", axs[1], "Contact pressure(MPa)")):
        for e in entries:
            y = profile(e, field, 0.024)
            if y is not None:
                a.plot(THETA, y * 1e-6, label=e["label"])
        a.set_xlabel("Circumferential direction(rad)")
        a.set_ylabel(lab + ", mid-plane, 24 ms")
        a.grid(True, alpha=0.3)
        a.legend(fontsize=8)
    _finish(fig, path, "Fig. 15: (a) fluid and (b) contact pressure for three radial clearances", entries)


def fig16(entries, path):
    g = _group(entries, lambda e: f"F={e['spec']['load']:g}N")
    _map(entries, path, "Fig. 16: radial clearance x static load", g, clearance_mm, [
        ("min_effective_clearance_m", 1e6, 0.0, "Effective clearance(\u00b5m), minimum"),
        ("peak_temperature_C", 1.0, 0.0, "Maximum temperature(\u2103)"),
        ("peak_fluid_pressure_Pa", 1e-6, 0.0, "Maximum fluid pressure(MPa)"),
        ("peak_contact_pressure_Pa", 1e-6, 0.0, "Maximum contact pressure(MPa)"),
    ])


def fig17(entries, path):
    fig, axs = plt.subplots(2, 2, figsize=(12, 8.5))
    _series(axs[0, 0], entries, "max_temperature", 1.0, -273.15, ylabel="Maximum temperature(\u2103)")
    _series(axs[0, 1], entries, "max_thermal_expansion", 1e6, ylabel="Thermal deformation(\u00b5m)")
    _series(axs[1, 0], entries, "max_contact_pressure", 1e-6, ylabel="Maximum contact pressure(MPa)")
    _series(axs[1, 0], entries, "max_fluid_pressure", 1e-6, style="--", suffix=" (fluid)",
            ylabel="Maximum contact (solid) / fluid (dashed) pressure(MPa)")
    a = axs[1, 1]
    for e in entries:
        for t in studies.FIG17_TIMES:
            y = profile(e, "temperature", t)
            if y is not None:
                a.plot(THETA, y - 273.15, label=f"{e['label']}, t={t * 1e3:g}ms")
    a.set_xlabel("Circumferential direction(rad)")
    a.set_ylabel("Temperature(\u2103), mid-plane")
    a.grid(True, alpha=0.3)
    for ax in axs.flat:
        ax.legend(fontsize=6)
    _finish(fig, path, "Fig. 17: shell thickness: (a) max. temperature, (b) thermal deformation, "
            "(c) max. pressures, (d) temperature profiles", entries)


def fig18(entries, path):
    g = _group(entries, lambda e: f"T_shell={e['spec']['params']['bearing.shell_thickness'] * 1e3:g}mm")
    _map(entries, path, "Fig. 18: shell thickness x radial clearance", g, clearance_mm, [
        ("peak_temperature_C", 1.0, 0.0, "Maximum temperature(\u2103)"),
        ("min_effective_clearance_m", 1e6, 0.0, "Effective radial clearance(\u00b5m), minimum"),
        ("peak_contact_pressure_Pa", 1e-6, 0.0, "Maximum contact pressure(MPa)"),
        ("peak_fluid_pressure_Pa", 1e-6, 0.0, "Maximum fluid pressure(MPa)"),
    ])


DRAW = {
    "fig5": lambda e, p: fig_verification_temperature(
        e, p, "Fig. 5: circumferential bore temperature, Proelss et al. cases (end of run)"),
    "fig6": lambda e, p: fig_verification_temperature(
        e, p, "Fig. 6: circumferential bore temperature, Kucinschi et al. bearing", all_times=True),
    "fig7": fig7,
    "fig8": fig8,
    "fig9": fig9,
    "fig10": fig10,
    "fig11": fig11,
    "fig12": lambda e, p: _five_panels(e, p, "Fig. 12: three acceleration times"),
    "fig13": fig13,
    "fig14": lambda e, p: _five_panels(e, p, "Fig. 14: three radial clearances"),
    "fig15": fig15,
    "fig16": fig16,
    "fig17": fig17,
    "fig18": fig18,
}


def draw(fig: str, entries, path) -> None:
    DRAW[fig](entries, path)
