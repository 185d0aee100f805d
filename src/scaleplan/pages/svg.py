"""Inline SVG for the HTML pages: escaping, colours, and the two generic charts (bars, lines).

Everything here returns text; no drawing library, no network, no script: a page opens the same
from a file, offline, in any browser.

>>> esc('<a & "b">')
'&lt;a &amp; &quot;b&quot;&gt;'
>>> chart = bar_chart("TCR", [("simple", [("ours", 96.0), ("paper", 92.0)])], unit="%")
>>> chart.count("<rect class=\\"bar\\""), "96.0" in chart
(2, True)
"""

from __future__ import annotations

import html
from collections.abc import Sequence

PALETTE = ("#4e79a7", "#f28e2b", "#59a14f", "#e15759", "#76b7b2", "#edc948", "#b07aa1", "#ff9da7", "#9c755f",
           "#bab0ac", "#86bcb6", "#d37295", "#fabfd2", "#8cd17d")

Series = Sequence[tuple[str, float | None]]
Points = Sequence[tuple[float, float | None]]


def esc(text: object) -> str:
    return html.escape(str(text), quote=True)


def colour(index: int) -> str:
    return PALETTE[index % len(PALETTE)]


def svg(width: float, height: float, body: str, *, label: str, css_class: str = "chart") -> str:
    return (f'<svg class="{css_class}" xmlns="http://www.w3.org/2000/svg" width="{width:.0f}" height="{height:.0f}" '
            f'viewBox="0 0 {width:.0f} {height:.0f}" role="img" aria-label="{esc(label)}">{body}</svg>')


def text(x: float, y: float, content: object, *, anchor: str = "start", size: int = 12, css: str = "",
         weight: str = "normal") -> str:
    extra = f' class="{css}"' if css else ""
    return (f'<text x="{x:.1f}" y="{y:.1f}" text-anchor="{anchor}" font-size="{size}" font-weight="{weight}"'
            f'{extra}>{esc(content)}</text>')


def legend(items: Sequence[tuple[str, str]], x: float, y: float) -> tuple[str, float]:
    """Coloured squares with labels in one row; returns the SVG and the row's width."""
    parts, at = [], x
    for name, fill in items:
        parts.append(f'<rect x="{at:.1f}" y="{y - 10:.1f}" width="12" height="12" fill="{fill}"/>')
        parts.append(text(at + 16, y, name, size=11))
        at += 28 + 7 * len(name)
    return "".join(parts), at - x


def bar_chart(title: str, groups: Sequence[tuple[str, Series]], *, unit: str = "", maximum: float | None = None,
              width: float = 720) -> str:
    """Grouped vertical bars: one group per label, one bar per series (a None value draws no bar)."""
    series = list(dict.fromkeys(name for _, values in groups for name, _ in values))
    values = [v for _, vs in groups for _, v in vs if v is not None]
    top = maximum if maximum is not None else max(values, default=1.0) * 1.1 or 1.0
    height, left, bottom, head = 270.0, 48.0, 40.0, 58.0
    plot_h = height - bottom - head
    group_w = (width - left - 10) / max(len(groups), 1)
    bar_w = min(28.0, (group_w - 12) / max(len(series), 1))
    parts = [text(left, 18, title, size=14, weight="bold")]
    key, _ = legend([(name, colour(i)) for i, name in enumerate(series)], left, 36)
    parts.append(key)
    for tick in range(5):
        level = top * tick / 4
        y = head + plot_h - plot_h * tick / 4
        parts.append(f'<line x1="{left}" x2="{width - 10}" y1="{y:.1f}" y2="{y:.1f}" class="grid"/>')
        parts.append(text(left - 6, y + 4, f"{level:.0f}{unit}" if top >= 10 else f"{level:.2f}{unit}",
                          anchor="end", size=10))
    for g, (label, group) in enumerate(groups):
        x0 = left + g * group_w + (group_w - bar_w * len(series)) / 2
        for name, value in group:
            if value is None:
                continue
            i = series.index(name)
            h = plot_h * min(value, top) / top
            x, y = x0 + i * bar_w, head + plot_h - h
            parts.append(f'<rect class="bar" x="{x:.1f}" y="{y:.1f}" width="{bar_w - 2:.1f}" height="{h:.1f}" '
                         f'fill="{colour(i)}"><title>{esc(f"{label}, {name}: {value:g}{unit}")}</title></rect>')
            parts.append(text(x + (bar_w - 2) / 2, y - 3, f"{value:.1f}", anchor="middle", size=9))
        parts.append(text(left + g * group_w + group_w / 2, height - bottom + 16, label, anchor="middle", size=11))
    parts.append(f'<line x1="{left}" x2="{width - 10}" y1="{head + plot_h}" y2="{head + plot_h}" class="axis"/>')
    return svg(width, height, "".join(parts), label=title)


def line_chart(title: str, xs: Sequence[float], lines: Sequence[tuple[str, Points]], *, unit: str = "",
               x_label: str = "", maximum: float | None = None, width: float = 520) -> str:
    """Lines over shared x values (drawn evenly spaced, labelled with the values); None values are left out."""
    values = [v for _, vs in lines for _, v in vs if v is not None]
    top = maximum if maximum is not None else max(values, default=1.0) * 1.1 or 1.0
    height, left, bottom, head = 240.0, 52.0, 44.0, 44.0
    plot_h, plot_w = height - bottom - head, width - left - 20
    parts = [text(left, 18, title, size=14, weight="bold")]
    key, _ = legend([(name, colour(i)) for i, (name, _) in enumerate(lines)], left, 36)
    parts.append(key)

    def at(index: int) -> float:
        return left + (plot_w * index / (len(xs) - 1) if len(xs) > 1 else plot_w / 2)

    for tick in range(5):
        y = head + plot_h - plot_h * tick / 4
        parts.append(f'<line x1="{left}" x2="{left + plot_w}" y1="{y:.1f}" y2="{y:.1f}" class="grid"/>')
        parts.append(text(left - 6, y + 4, f"{top * tick / 4:.3g}{unit}", anchor="end", size=10))
    for index, x in enumerate(xs):
        parts.append(text(at(index), head + plot_h + 16, f"{x:g}", anchor="middle", size=11))
    if x_label:
        parts.append(text(left + plot_w / 2, height - 6, x_label, anchor="middle", size=11))
    for i, (name, points) in enumerate(lines):
        known = {x: v for x, v in points if v is not None}
        coords = [(at(k), head + plot_h - plot_h * known[x] / top) for k, x in enumerate(xs) if x in known]
        path = " ".join(f"{px:.1f},{py:.1f}" for px, py in coords)
        parts.append(f'<polyline class="line" points="{path}" fill="none" stroke="{colour(i)}" stroke-width="2"/>')
        for (px, py), x in zip(coords, [x for x in xs if x in known], strict=True):
            parts.append(f'<circle cx="{px:.1f}" cy="{py:.1f}" r="3.5" fill="{colour(i)}">'
                         f'<title>{esc(f"{name}, {x:g}: {known[x]:g}{unit}")}</title></circle>')
    return svg(width, height, "".join(parts), label=title)


PAGE_CSS = """
body{font-family:system-ui,-apple-system,"Segoe UI",sans-serif;margin:24px auto;max-width:1100px;color:#222;
padding:0 16px}
h1{font-size:22px}h2{font-size:17px;margin-top:32px;border-bottom:1px solid #ddd;padding-bottom:4px}
table{border-collapse:collapse;font-size:13px;margin:8px 0}td,th{border:1px solid #ddd;padding:3px 8px;
text-align:left}th{background:#f4f4f4}.ok{color:#2a7a2a}.bad{color:#b02a2a}.dim{color:#777}
svg{display:block;margin:8px 0;max-width:100%;height:auto}svg text{fill:#222;font-family:inherit}
.grid{stroke:#eee}.axis{stroke:#888}.lane{fill:#f7f7f7}.idle{fill:url(#idle)}
.failed{stroke:#b02a2a;stroke-width:3}svg text.on-bar{fill:#fff}
svg text.bad{fill:#b02a2a}svg text.dim{fill:#777}ul.goals{list-style:none;padding-left:0}ul.goals li{margin:2px 0}
"""


def page(title: str, body: str) -> str:
    """A whole self-contained HTML page."""
    return (f'<!DOCTYPE html>\n<html lang="en"><head><meta charset="utf-8"><title>{esc(title)}</title>'
            f"<style>{PAGE_CSS}</style></head><body>\n{body}\n</body></html>\n")


def html_table(columns: Sequence[str], rows: Sequence[Sequence[object]]) -> str:
    head = "".join(f"<th>{esc(c)}</th>" for c in columns)
    body = "".join("<tr>" + "".join(f"<td>{esc(c)}</td>" for c in row) + "</tr>" for row in rows)
    return f"<table><thead><tr>{head}</tr></thead><tbody>{body}</tbody></table>"
