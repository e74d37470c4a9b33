"""Renames lupdate's contexts to the ones the code translates in (see update.sh) and merges
contexts that end up with the same name."""
import sys
import xml.etree.ElementTree as ET

QOBJECTS = {"LayersDock", "MainWindow", "RouteDock", "SceneOverlay", "Session", "VehicleDock"}
RENAME = {"PolygonTool": "Tools", "PoseTool": "Tools", "SelectTool": "Tools", "offroad::gui": "Files"}

path = sys.argv[1]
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
tree.write(path, encoding="utf-8", xml_declaration=True)
