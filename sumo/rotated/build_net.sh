#!/usr/bin/env bash
# Regenerate road.net.xml from the plain-XML sources in this folder.
# netconvert comes from the eclipse-sumo PyPI package (see python/requirements.txt):
# it is taken from PATH, else from $SUMO_HOME/bin, else located via `python -c 'import sumo'`.
# Usage: bash build_net.sh            (PYTHON=/path/to/venv/bin/python to pick the interpreter)
set -euo pipefail
cd "$(dirname "$0")"
NETCONVERT="${NETCONVERT:-}"
if [ -z "$NETCONVERT" ]; then
    if command -v netconvert >/dev/null 2>&1; then
        NETCONVERT="$(command -v netconvert)"
    elif [ -n "${SUMO_HOME:-}" ] && [ -x "$SUMO_HOME/bin/netconvert" ]; then
        NETCONVERT="$SUMO_HOME/bin/netconvert"
    else
        PY="${PYTHON:-python3}"
        SH="$("$PY" -c 'import sumo; print(sumo.SUMO_HOME)' 2>/dev/null || true)"
        if [ -n "$SH" ] && [ -x "$SH/bin/netconvert" ]; then
            NETCONVERT="$SH/bin/netconvert"
            export SUMO_HOME="$SH"  # else netconvert warns and skips XML validation
        else
            echo "netconvert not found: pip install -r python/requirements.txt (eclipse-sumo) or set NETCONVERT" >&2
            exit 1
        fi
    fi
fi
"$NETCONVERT" \
    --node-files road.nod.xml \
    --edge-files road.edg.xml \
    --connection-files road.con.xml \
    --offset.disable-normalization true \
    --no-turnarounds true \
    --output.street-names false \
    --precision 6 \
    --output-file road.net.xml
