"""Print a domain's action graph (Scale-Plan §III-A): PRE/EFF per action, strict and relaxed edges.

scaleplan graph --domain household --format text
scaleplan graph --domain my-domain.pddl --format dot > graph.dot
scaleplan graph --domain household --format svg > graph.svg     (or html: a page with the picture)
scaleplan graph --domain my-domain.pddl --goal-actions "pick; place"   # + the backward DFS from them

PRE and EFF are sets of literals: a delete effect is a negative literal that satisfies a negative
precondition (docs/action-graph-and-filtering.md).
"""

from __future__ import annotations

import argparse
import sys

from scaleplan.domains import load_domain
from scaleplan.errors import InputError
from scaleplan.graph.action_graph import action_graph
from scaleplan.pages.graph_picture import action_graph_page, action_graph_svg

FORMATS = ("text", "json", "dot", "svg", "html")


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.formatter_class = argparse.RawDescriptionHelpFormatter
    parser.add_argument("--domain", required=True, help="a built-in domain name (household, ai2thor) or a PDDL file")
    parser.add_argument("--format", choices=FORMATS, default="text", help="default: text")
    parser.add_argument("--goal-actions", default=None, metavar="NAMES",
                        help='action schemas to search backwards from, e.g. "pick; place" (text format only)')


def run(args: argparse.Namespace) -> int:
    graph = action_graph(load_domain(args.domain))
    search = ""
    if args.goal_actions is not None:
        names = [n.strip().lower() for n in args.goal_actions.replace(",", ";").split(";") if n.strip()]
        unknown = [n for n in names if n not in graph.nodes]
        if unknown or not names:
            raise InputError(f"--goal-actions: unknown action(s) {', '.join(unknown) or '(none given)'}; "
                             f"the domain has {', '.join(graph.nodes)}")
        if args.format != "text":
            raise InputError("--goal-actions prints the search as text: use --format text")
        search = (f"backward DFS from {', '.join(names)} (strict edges first): "
                  f"{', '.join(graph.backward_order(tuple(names)))}\n")
    render = {"text": graph.to_text, "json": graph.to_json, "dot": graph.to_dot,
              "svg": lambda: action_graph_svg(graph) + "\n", "html": lambda: action_graph_page(graph)}[args.format]
    sys.stdout.write(render() + search)
    return 0
