"""Serve planning over HTTP on this machine, keeping whatever loads once per process warm between calls.

Example:
  scaleplan serve --port 8765 &
  curl -s http://127.0.0.1:8765/health
  curl -s -X POST http://127.0.0.1:8765/plan -H 'Content-Type: application/json' \\
       -d '{"instruction": "Put the apple in the fridge", "execute": true}'

POST /plan takes the fields of scaleplan plan (instruction, scene, robots, llm, base_url, mode, planner,
execute, sim, llm_timeout) and answers what scaleplan plan --json prints. Bodies over --max-body bytes get
413, requests over --time-limit seconds 504, bad input 400, an unusable model server 502.
It listens on 127.0.0.1 only unless --host says otherwise; there is no authentication.
"""

from __future__ import annotations

import argparse
import math
import sys

from scaleplan.errors import InputError
from scaleplan.service import ServiceConfig, make_server


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.formatter_class = argparse.RawDescriptionHelpFormatter
    parser.add_argument("--host", default="127.0.0.1", help="address to listen on (default 127.0.0.1: this machine)")
    parser.add_argument("--port", type=int, default=8765, help="port (default 8765; 0 picks a free one)")
    parser.add_argument("--max-body", type=int, default=64 * 1024, metavar="BYTES",
                        help="largest request body accepted (default 65536)")
    parser.add_argument("--time-limit", type=float, default=120.0, metavar="S",
                        help="seconds per request before it is stopped with 504 (default 120)")
    parser.add_argument("--no-warm-up", action="store_true", help="do not plan a warm-up instruction at start")


def run(args: argparse.Namespace) -> int:
    if not (math.isfinite(args.time_limit) and args.time_limit > 0):
        raise InputError(f"--time-limit must be a positive number of seconds, got {args.time_limit:g}")
    if args.max_body <= 0:
        raise InputError(f"--max-body must be positive, got {args.max_body}")
    if not 0 <= args.port <= 65535:
        raise InputError(f"--port must be 0-65535, got {args.port}")
    config = ServiceConfig(args.host, args.port, args.max_body, args.time_limit, not args.no_warm_up)
    try:
        server, planner = make_server(config)
    except OSError as exc:
        raise InputError(f"cannot listen on {args.host}:{args.port}: {exc.strerror or exc}") from None
    planner.start()
    port = server.server_address[1]
    print(f"scaleplan serve: listening on http://{config.host}:{port} (GET /health, POST /plan); Ctrl-C stops",
          file=sys.stderr, flush=True)
    try:
        server.serve_forever()
    except KeyboardInterrupt:
        print("scaleplan serve: stopped", file=sys.stderr)
    finally:
        server.server_close()
        planner.stop()
    return 0
