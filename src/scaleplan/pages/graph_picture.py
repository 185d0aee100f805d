"""The action graph as SVG: schemas on a circle, strict edges solid, relaxed edges dashed, kept schemas filled.

>>> from scaleplan.domains import load_domain
>>> from scaleplan.graph.action_graph import action_graph
>>> picture = action_graph_svg(action_graph(load_domain("household")), kept=("gotoobject", "openobject"))
>>> picture.count('class="node kept"'), picture.count('class="node"'), "strict edge" in picture
(2, 33, True)
"""

from __future__ import annotations

import math
from collections.abc import Collection

from scaleplan.graph.action_graph import ActionGraph
from scaleplan.pages.svg import esc, legend, page, svg, text

KEPT = "#f28e2b"
STRICT = "#333333"
RELAXED = "#9aa7b8"


def _edge(a: tuple[float, float], b: tuple[float, float], *, strict: bool, lit: bool, radius: float) -> str:
    (x1, y1), (x2, y2) = a, b
    length = math.hypot(x2 - x1, y2 - y1) or 1.0
    ux, uy = (x2 - x1) / length, (y2 - y1) / length
    sx, sy, ex, ey = x1 + ux * radius, y1 + uy * radius, x2 - ux * (radius + 2), y2 - uy * (radius + 2)
    # bend each edge a little to one side, so a->b and b->a stay apart
    cx, cy = (sx + ex) / 2 - uy * length * 0.12, (sy + ey) / 2 + ux * length * 0.12
    stroke = STRICT if strict else RELAXED
    style = f'stroke="{stroke}" stroke-width="{1.8 if strict else 1.0}"'
    if not strict:
        style += ' stroke-dasharray="5,4"'
    opacity = 1.0 if lit else 0.25
    marker = "strict-arrow" if strict else "relaxed-arrow"
    kind = "strict" if strict else "relaxed"
    return (f'<path class="{kind}-edge" d="M{sx:.1f},{sy:.1f} Q{cx:.1f},{cy:.1f} {ex:.1f},{ey:.1f}" fill="none" '
            f'{style} opacity="{opacity}" marker-end="url(#{marker})"/>')


def action_graph_svg(graph: ActionGraph, kept: Collection[str] = (), *, title: str = "") -> str:
    """The graph on a circle; with ``kept``, those schemas are filled and the edges between them drawn bold."""
    kept_set = set(kept)
    count = max(len(graph.nodes), 1)
    size, radius, node_r = 760.0, 250.0, 9.0
    cx, cy = size / 2 + 80, 80 + radius + 30
    places = {}
    for i, name in enumerate(graph.nodes):
        angle = 2 * math.pi * i / count - math.pi / 2
        places[name] = (cx + radius * math.cos(angle), cy + radius * math.sin(angle))
    defs = (
        "<defs>"
        f'<marker id="strict-arrow" viewBox="0 0 10 10" refX="9" refY="5" markerWidth="7" markerHeight="7" '
        f'orient="auto"><path d="M0,0 L10,5 L0,10 z" fill="{STRICT}"/></marker>'
        f'<marker id="relaxed-arrow" viewBox="0 0 10 10" refX="9" refY="5" markerWidth="6" markerHeight="6" '
        f'orient="auto"><path d="M0,0 L10,5 L0,10 z" fill="{RELAXED}"/></marker>'
        "</defs>"
    )
    parts = [defs, text(16, 22, title or f"action graph of {graph.domain_name}: {len(graph.nodes)} schemas, "
                        f"{len(graph.strict_edges)} strict and {len(graph.relaxed_edges)} relaxed edges",
                        size=14, weight="bold")]
    key, width = legend([("kept by filtering", KEPT), ("not kept", "#ffffff")], 16, 46)
    parts.append(key)
    at = 16 + width + 10
    parts.append(f'<line x1="{at}" x2="{at + 36}" y1="42" y2="42" stroke="{STRICT}" stroke-width="1.8"/>')
    parts.append(text(at + 42, 46, "strict edge: PRE(b) ⊆ EFF(a)", size=11))
    at += 240
    parts.append(f'<line x1="{at}" x2="{at + 36}" y1="42" y2="42" stroke="{RELAXED}" stroke-dasharray="5,4"/>')
    parts.append(text(at + 42, 46, "relaxed edge: PRE(b) ∩ EFF(a) ≠ ∅", size=11))
    strict = set(graph.strict_edges)
    for a, b in sorted(graph.relaxed_edges):
        lit = not kept_set or (a in kept_set and b in kept_set)
        parts.append(_edge(places[a], places[b], strict=False, lit=lit, radius=node_r))
    for a, b in sorted(strict):
        lit = not kept_set or (a in kept_set and b in kept_set)
        parts.append(_edge(places[a], places[b], strict=True, lit=lit, radius=node_r))
    for i, name in enumerate(graph.nodes):
        x, y = places[name]
        angle = 2 * math.pi * i / count - math.pi / 2
        is_kept = name in kept_set
        fill = KEPT if is_kept else "#ffffff"
        css = "node kept" if is_kept else "node"
        parts.append(f'<circle class="{css}" cx="{x:.1f}" cy="{y:.1f}" r="{node_r}" fill="{fill}" stroke="#555">'
                     f"<title>{esc(name)}</title></circle>")
        lx, ly = x + 16 * math.cos(angle), y + 16 * math.sin(angle) + 4
        anchor = "start" if math.cos(angle) > 0.2 else "end" if math.cos(angle) < -0.2 else "middle"
        parts.append(text(lx, ly, name, anchor=anchor, size=11, weight="bold" if is_kept else "normal"))
    return svg(size + 160, cy + radius + 50, "".join(parts), label="action graph", css_class="graph")


def action_graph_page(graph: ActionGraph) -> str:
    """``scaleplan graph --format html``: the picture and the edges as a list."""
    strict = "".join(f"<li>{esc(a)} → {esc(b)}</li>" for a, b in graph.strict_edges)
    body = (f"<h1>Action graph of {esc(graph.domain_name)}</h1>{action_graph_svg(graph)}"
            f"<h2>Strict edges ({len(graph.strict_edges)})</h2><ul>{strict}</ul>"
            f"<p class=\"dim\">{len(graph.relaxed_edges)} relaxed edges are drawn dashed; "
            "<code>scaleplan graph --format text</code> lists them.</p>")
    return page(f"action graph of {graph.domain_name}", body)
