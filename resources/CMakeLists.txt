# resources: icons, the Qt resource file and the bundled demo map.
# The demo map is generated at build time by offroad-mapgen (deterministic, seed 1) into
# ${OFFROAD_DEMO_DIR}; the demo script, the GUI and the tests use it.
if(TARGET offroad-mapgen)
  set(_demo_outputs ${OFFROAD_DEMO_DIR}/base.tif ${OFFROAD_DEMO_DIR}/trails.geojson)
  add_custom_command(
    OUTPUT ${_demo_outputs}
    COMMAND offroad-mapgen --preset demo --out ${OFFROAD_DEMO_DIR} --quiet
    DEPENDS offroad-mapgen
    COMMENT "Generating the demo map in ${OFFROAD_DEMO_DIR}"
    VERBATIM)
  add_custom_target(demo-map ALL DEPENDS ${_demo_outputs})
endif()
