"""Renames lupdate's contexts to the ones the code translates in (see update.sh) and merges
contexts that end up with the same name. With --previous OLD.ts: a message whose context, source
and translation are those of a finished message in OLD.ts is finished again (lupdate marks the
messages of the contexts it renamed back as unfinished)."""
import sys
import xml.etree.ElementTree as ET

QOBJECTS = {"LayersDock", "MainWindow", "ProfilePlot", "RouteDock", "SceneOverlay", "Session",
            "VehicleDock"}
RENAME = {"PolygonTool": "Tools", "PoseTool": "Tools", "SelectTool": "Tools", "offroad::gui": "Files"}

path = sys.argv[1]
previous = sys.argv[3] if len(sys.argv) == 4 and sys.argv[2] == "--previous" else None
tree = ET.parse(path)
root = tree.getroot()
merged = {}
for ctx in list(root.findall("context")):
    name = ctx.find("name").text
    if name in QOBJECTS:
        name = "offroad::gui::" + name
    name = RENAME.get(name, name)
    ctx.find("name").text = name
    if name in merged:
        for msg in ctx.findall("message"):
            merged[name].append(msg)
        root.remove(ctx)
    else:
        merged[name] = ctx
if previous:
    finished = set()
    for ctx in ET.parse(previous).getroot().findall("context"):
        for msg in ctx.findall("message"):
            tr = msg.find("translation")
            if tr is not None and tr.get("type") is None and tr.text:
                finished.add((ctx.find("name").text, msg.find("source").text, tr.text))
    for name, ctx in merged.items():
        for msg in ctx.findall("message"):
            tr = msg.find("translation")
            if tr is not None and tr.get("type") == "unfinished" and \
                    (name, msg.find("source").text, tr.text) in finished:
                del tr.attrib["type"]
tree.write(path, encoding="utf-8", xml_declaration=True)
