"""python -m antumbra info [--plugins FOLDER ...] [--json]

Lists the plugins found (the library's default folder or $ANTUMBRA_PLUGIN_PATH unless
folders are given), what each technique declares and its parameters. It makes its own
headless EGL context, since the library needs a GL context to exist.
"""
from __future__ import annotations

import argparse
import json
import logging
import sys
from typing import Any, Dict, List, Optional, Sequence

from . import Context, Plugin, default_plugin_folder
from .egl import HeadlessContext
from .errors import AntumbraError


def plugin_summary(plugin: Plugin) -> Dict[str, Any]:
    info = plugin.info
    return {
        "name": info.name,
        "version": info.version,
        "description": info.description,
        "path": info.path,
        "interface_version": info.interface_version,
        "light_types": [t.label for t in sorted(info.light_types)],
        "output": info.output.name.lower(),
        "exact": info.exact,
        "needs_stencil": info.needs_stencil,
        "needs_normals": info.needs_normals,
        "uses_normals": info.uses_normals,
        "fractional": info.fractional,
        "parameters": [{
            "name": p.name, "id": p.id, "type": p.type.name.lower(),
            "description": p.description, "min": p.min, "max": p.max, "default": p.default,
            "enum_labels": list(p.enum_labels), "sweep_values": list(p.sweep_values),
            "flags": [str(f.name).lower() for f in type(p.flags) if f & p.flags],
        } for p in plugin.parameters],
    }


def print_text(ctx: Context, folders: Sequence[str], plugins: List[Plugin]) -> None:
    major, minor, patch = ctx.library_version
    print(f"antumbra {major}.{minor}.{patch}: {ctx.library_path}")
    print(f"plugin folder(s): {', '.join(folders) or default_plugin_folder()}")
    print(f"{len(plugins)} plugin(s)")
    for plugin in plugins:
        info = plugin.info
        traits = ["exact" if info.exact else "approximate"]
        traits += [name for name, on in (("needs stencil", info.needs_stencil),
                                         ("needs normals", info.needs_normals),
                                         ("uses normals", info.uses_normals and not info.needs_normals),
                                         ("fractional", info.fractional)) if on]
        print(f"\n{info.name} {info.version}: {info.description}")
        print(f"  file: {info.path}")
        print(f"  lights: {' '.join(t.label for t in sorted(info.light_types)) or '-'}; "
              f"output: {info.output.name.lower().replace('_', ' ')}; {', '.join(traits)}")
        if not plugin.parameters:
            print("  parameters: none")
        for parameter in plugin.parameters:
            print(f"  - {parameter.describe()}")
            if parameter.description:
                print(f"      {parameter.description}")


def info(folders: Sequence[str], as_json: bool) -> int:
    with HeadlessContext(), Context() as ctx:
        if folders:
            for folder in folders:
                ctx.scan_plugins(folder)
        else:
            ctx.scan_plugins()
        plugins = ctx.plugins
        if as_json:
            json.dump({"library": ctx.library_path,
                       "version": ".".join(map(str, ctx.library_version)),
                       "plugins": [plugin_summary(p) for p in plugins]}, sys.stdout, indent=2)
            print()
        else:
            print_text(ctx, folders, plugins)
    return 0


def main(argv: Optional[Sequence[str]] = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m antumbra",
                                     description="antumbra's Python binding")
    commands = parser.add_subparsers(dest="command", required=True)
    info_parser = commands.add_parser("info", help="list the plugins found and what they declare")
    info_parser.add_argument("--plugins", action="append", default=[], metavar="FOLDER",
                             help="scan FOLDER instead of the default (repeatable)")
    info_parser.add_argument("--json", action="store_true", help="print JSON")
    args = parser.parse_args(argv)
    logging.basicConfig(format="antumbra: %(levelname)s: %(message)s", level=logging.WARNING)
    try:
        return info(args.plugins, args.json)
    except AntumbraError as error:
        print(f"antumbra: {error}", file=sys.stderr)
        return 1


def main_info() -> int:
    """The antumbra-info console script: python -m antumbra info."""
    return main(["info", *sys.argv[1:]])


if __name__ == "__main__":
    sys.exit(main())
