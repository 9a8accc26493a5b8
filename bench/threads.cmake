target_compile_definitions(${name} PRIVATE FLOE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(${name} floecoupler fluid_service ice_service)
