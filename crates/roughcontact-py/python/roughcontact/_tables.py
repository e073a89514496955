"""Tables and pictures of results: ``to_pandas()`` (pandas) and ``plot()`` (matplotlib).

Both libraries are optional: neither is a dependency of the package; each method imports
its library when called and says how to install it when it is missing.
"""

from __future__ import annotations

import numpy as np


def _pandas():
    try:
        import pandas
    except ImportError:
        raise ImportError("to_pandas() needs pandas, which is not installed: pip install pandas") from None
    return pandas


def _axes(ax):
    if ax is not None:
        return ax
    try:
        import matplotlib.pyplot as plt
    except ImportError:
        raise ImportError("plot() needs matplotlib, which is not installed: pip install matplotlib") from None
    return plt.subplots(figsize=(6.4, 4.4))[1]


class Table(dict):
    """Columns of equal length (numpy arrays; ``errors`` a list, ``None`` where solved), as
    returned by :func:`sweep`, :func:`solve_batch` and :func:`thermal_range`. A ``dict``,
    with :meth:`to_pandas` and :meth:`plot`."""

    #: what the table is over (``"load"`` or ``"gas_pressure"`` for a thermal range)
    over = None

    def to_pandas(self):
        """The columns as a ``pandas.DataFrame`` (one row per case; arrays of more than
        one dimension are flattened, C order)."""
        pd = _pandas()
        return pd.DataFrame({k: (np.ravel(v) if isinstance(v, np.ndarray) else list(v)) for k, v in self.items()})

    def plot(self, x=None, y=None, ax=None, logx=None, logy=None):
        """Draws ``y`` against ``x`` (names of columns) on ``ax`` (a new figure when
        ``None``) and returns the axes. A thermal range draws ``joint_resistance`` and its
        elements against its ``over`` column, log-log, by default."""
        ax = _axes(ax)
        x = x or self.over
        if x is None:
            raise TypeError("plot(x=..., y=...): name the columns to draw (keys: " + ", ".join(self) + ")")
        if y is None:
            if self.over is None:
                raise TypeError("plot(x=..., y=...): name the column to draw against " + x)
            y = [k for k in ("joint_resistance", "micro_resistance", "macro_resistance", "microgap_resistance",
                             "macrogap_resistance", "radiation_resistance")
                 if k in self and np.any(np.isfinite(np.asarray(self[k], dtype=float)))]
        for name in [x] + ([y] if isinstance(y, str) else list(y)):
            if name not in self:
                raise KeyError(f"{name!r}: not a column (keys: {', '.join(self)})")
        for name in ([y] if isinstance(y, str) else y):
            ax.plot(np.ravel(self[x]), np.ravel(self[name]), "-" if name == "joint_resistance" else "--",
                    marker="o" if name == "joint_resistance" else None, ms=3, label=name)
        unit = {"load": "N", "gas_pressure": "Pa"}.get(x)
        ax.set_xlabel(f"{x} ({unit})" if unit else x)
        if self.over is not None:
            ax.set_ylabel("thermal resistance (K/W)")
        if logx if logx is not None else self.over is not None:
            ax.set_xscale("log")
        if logy if logy is not None else self.over is not None:
            ax.set_yscale("log")
        ax.legend()
        ax.grid(True, which="both", alpha=0.3)
        return ax


def _columns(data):
    """Columns of the uncertainty's samples: inputs and outputs by name, ``base``, ``failure``."""
    out = {"row": data["row"].astype(int), "base": data["base"]}
    for part in ("inputs", "outputs"):
        for name, values in data[part].items():
            out[name if name not in out else f"{part}.{name}"] = values
    out["failure"] = list(data["failure"])
    return out


def _flat_row(row, prefix=""):
    """One row of the flat contact, flattened: ``area_fraction`` (the boundary elements'
    mean), ``area_fraction_std_error``, ``persson.area_fraction``, ``model.stiffness``, ...;
    NaN where a value is absent."""
    out = {}
    for k, v in row.items():
        name = prefix + k
        if isinstance(v, dict) and "mean" in v:
            out[name] = v["mean"]
            out[name + "_std_error"] = np.nan if v["std_error"] is None else v["std_error"]
        elif isinstance(v, dict):
            out.update(_flat_row(v, name + "."))
        else:
            out[name] = np.nan if v is None else v
    return out


def result_frame(result, table=None):
    """``Result.to_pandas``: see its docstring."""
    pd = _pandas()
    data = result.to_dict()
    command = data.get("command")

    def only(name):
        # a result with one table takes its name or none: another name is refused
        if table is not None and table != name:
            raise ValueError(f"table = {table!r}: {command or 'this result'} has one table, {name!r}")

    if command == "persson":
        only("rows")
        return pd.DataFrame([{k: (np.nan if v is None else v) for k, v in r.items()} for r in data["rows"]])
    if command == "deterministic" and data.get("geometry") == "flat":
        only("rows")
        return pd.DataFrame([_flat_row(r) for r in data["rows"]])
    if command == "export":
        only("rows")
        rows = data["rows"] or data["gap_rows"]
        return pd.DataFrame([{k: (np.nan if v is None else v) for k, v in r.items()} for r in rows])
    if command == "uncertainty":
        only("samples")
        return pd.DataFrame(_columns(data["sample_data"]))
    if command == "calibrate":
        table = table or "fit"
        if table not in ("fit", "prediction"):
            raise ValueError(f"table = {table!r}: a calibration has \"fit\" (at the data) and \"prediction\"")
        return pd.DataFrame(list(data[table] or []))
    if "materials" in data and command in (None, "materials"):
        only("materials")
        return pd.DataFrame([{k: v for k, v in m.items() if not isinstance(v, (dict, list))} for m in data["materials"]])
    profile = data.get("profile")
    if isinstance(profile, dict):
        only("profile")
        return pd.DataFrame({k: v for k, v in profile.items() if isinstance(v, np.ndarray)})
    raise TypeError(f"{command or 'this result'}: no table to give (results with one: solve and "
                    "deterministic (the profile; the flat: its rows), uncertainty (the samples), calibrate, materials, "
                    "export_table and persson (the rows))")


def result_plot(result, ax=None, output=None, bins=40):
    """``Result.plot``: see its docstring."""
    data = result.to_dict()
    command = data.get("command")
    if command == "uncertainty":
        ax = _axes(ax)
        outputs = data["sample_data"]["outputs"]
        output = output or ("joint_resistance" if "joint_resistance" in outputs else "max_pressure")
        if output not in outputs:
            raise KeyError(f"output = {output!r}: not an output of this run ({', '.join(outputs)})")
        base = np.asarray(data["sample_data"]["base"], dtype=bool)
        values = np.asarray(outputs[output], dtype=float)[base]
        values = values[np.isfinite(values)]
        unit = (data.get("units") or {}).get(output, "")
        ax.hist(values, bins=bins, color="#005ab5", alpha=0.8)
        stats = (data.get("outputs") or {}).get(output) or {}
        # the report's percentiles (p05, p50, p95 by default) as lines
        for key, value in stats.items():
            if key.startswith("p") and key[1:].replace("_", "").isdigit() and value is not None:
                ax.axvline(value, color="#dc3220", ls="--", lw=1)
                ax.annotate(key, (value, 1), xycoords=("data", "axes fraction"), ha="center", va="bottom",
                            fontsize=8)
        ax.set_xlabel(f"{output} ({unit})" if unit else output)
        ax.set_ylabel("samples per bin")
        ax.set_title(f"{output}: {values.size} samples")
        return ax
    if command == "persson":
        ax = _axes(ax)
        rows = data["rows"]
        p = np.array([r["pressure"] for r in rows]) * 1e-6
        h = data["spectrum"]["height_rms"]
        ax.plot(p, [r["area_fraction"] for r in rows], "-", color="#005ab5", label="A/A0")
        ax.plot(p, [r["separation"] / h for r in rows], "-", color="#dc3220", label="u / h_rms")
        if data.get("conductivity"):
            k = data["conductivity"]
            ax.plot(p, [r["joint_conductance"] * h / k for r in rows], "--", color="#008c46",
                    label="h_j h_rms / k_s")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("nominal pressure p (MPa)")
        ax.set_ylabel("A/A0, u/h_rms, h_j h_rms/k_s (-)")
        ax.set_title(f"Persson's theory ({data['correction']})")
        ax.legend()
        return ax
    if command == "deterministic" and data.get("geometry") == "flat":
        ax = _axes(ax)
        rows = data["rows"]
        p = np.array([r["pressure"] for r in rows]) * 1e-6
        h = data["surface"]["roughness"]
        mean = lambda rs, f: np.array([f(r)["mean"] for r in rs])
        for key, scale, color, label in (("area_fraction", 1.0, "#005ab5", "A/A0"),
                                          ("mean_gap", 1.0 / h, "#dc3220", "u / h_rms")):
            bem = mean(rows, lambda r: r[key]) * scale
            se = np.array([(r[key]["std_error"] or 0.0) for r in rows]) * scale
            ax.errorbar(p, bem, yerr=se, fmt="o", ms=4, color=color, label=f"{label}, boundary elements")
            theory = "area_fraction" if key == "area_fraction" else "separation"
            ax.plot(p, mean(rows, lambda r: r["persson"][theory]) * scale, "-", color=color,
                    label=f"{label}, Persson")
            if all(r.get("model") for r in rows):
                model = "area_fraction" if key == "area_fraction" else "separation"
                ax.plot(p, np.array([r["model"][model] for r in rows]) * scale, ":", color=color,
                        label=f"{label}, flat-flat model")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("nominal pressure p (MPa)")
        ax.set_ylabel("A/A0, u/h_rms (-)")
        ax.set_title(f"Flat contact on realised surfaces ({data['seeds']} seeds, {data['grid']}^2)")
        ax.legend(fontsize=8)
        return ax
    if command == "calibrate":
        ax = _axes(ax)
        fit = data["fit"] or []
        c = np.array([f["condition"] for f in fit])
        ax.plot(c, [f["measured"] for f in fit], "ko", ms=4, label="measured")
        ax.plot(c, [f["map"] for f in fit], "-", color="#005ab5", label="model at the MAP")
        if all(f.get("p05") is not None for f in fit):
            ax.fill_between(c, [f["p05"] for f in fit], [f["p95"] for f in fit], color="#005ab5", alpha=0.15,
                            label="90 % band")
            ax.fill_between(c, [f["p25"] for f in fit], [f["p75"] for f in fit], color="#005ab5", alpha=0.3,
                            label="50 % band")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel(data["condition"])
        ax.set_ylabel(data["measured"])
        ax.legend()
        return ax
    profile = data.get("profile")
    if isinstance(profile, dict) and "pressure" in profile:
        ax = _axes(ax)
        r = np.asarray(profile["r"]) * 1e3
        ax.plot(r, np.asarray(profile["pressure"]) * 1e-6, "-", color="#005ab5", label="rough (this model)")
        hertz = data.get("hertz")
        if isinstance(hertz, dict) and hertz.get("contact_radius"):
            a, p0 = hertz["contact_radius"], hertz["max_pressure"]
            rh = np.linspace(0, a, 200)
            ax.plot(rh * 1e3, p0 * np.sqrt(np.clip(1 - (rh / a) ** 2, 0, None)) * 1e-6, "--", color="#dc3220",
                    label="Hertz (smooth)")
        a_l = data.get("macrocontact_radius")
        # a deterministic ensemble's a_L is a statistic: its mean
        if isinstance(a_l, dict):
            a_l = a_l.get("mean")
        if a_l:
            ax.axvline(a_l * 1e3, color="0.4", lw=1, ls=":", label="a_L")
        ax.set_xlabel("r (mm)")
        ax.set_ylabel("pressure (MPa)")
        ax.legend()
        return ax
    raise TypeError(f"{command or 'this result'}: no picture to draw (results with one: solve and "
                    "deterministic (pressure profile; the flat: A/A0 and u against p), uncertainty (histogram), calibrate (fit and bands), persson (A/A0, u, h against p); "
                    "thermal_range(...).plot() draws R_j against load)")
