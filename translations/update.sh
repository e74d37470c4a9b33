#!/usr/bin/env bash
# Refreshes the .ts files from the sources (run from anywhere), then fixes the contexts lupdate
# 6.4 gets wrong for C++17 nested namespaces ("namespace offroad::gui {"): Q_OBJECT classes
# translate in "offroad::gui::Class", the tools in "Tools", files.cpp in "Files".
set -euo pipefail
cd "$(dirname "$0")/.."
LUPDATE=${LUPDATE:-/usr/lib/qt6/bin/lupdate}
previous=$(mktemp)
trap 'rm -f "$previous"' EXIT
for ts in translations/offroad-planner_*.ts; do
  cp "$ts" "$previous"
  "$LUPDATE" -silent widgets/gui app/gui -ts "$ts" -no-obsolete
  python3 translations/fix_contexts.py "$ts" --previous "$previous"
done
