"""Print a domain's action graph (Scale-Plan §III-A): PRE/EFF per action, strict and relaxed edges.

scaleplan graph --domain household --format text
scaleplan graph --domain my-domain.pddl --format dot > graph.dot
scaleplan graph --domain household --format svg > graph.svg     (or html: a page with the picture)
"""

from __future__ import annotations

import argparse
import sys

from scaleplan.domains import load_domain
from scaleplan.graph.action_graph import action_graph
from scaleplan.pages.graph_picture import action_graph_page, action_graph_svg

FORMATS = ("text", "json", "dot", "svg", "html")


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.formatter_class = argparse.RawDescriptionHelpFormatter
    parser.add_argument("--domain", required=True, help="a built-in domain name (household, ai2thor) or a PDDL file")
    parser.add_argument("--format", choices=FORMATS, default="text", help="default: text")


def run(args: argparse.Namespace) -> int:
    graph = action_graph(load_domain(args.domain))
    render = {"text": graph.to_text, "json": graph.to_json, "dot": graph.to_dot,
              "svg": lambda: action_graph_svg(graph) + "\n", "html": lambda: action_graph_page(graph)}[args.format]
    sys.stdout.write(render())
    return 0
