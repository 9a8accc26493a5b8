# floe_service_kit: request dispatch and the service main shared by every solver service.
add_library(floe_service_kit src/handler.cpp src/outputs.cpp src/service_main.cpp src/thread_tuner.cpp)
target_include_directories(floe_service_kit PUBLIC include)
target_link_libraries(floe_service_kit PUBLIC floe_proto floe_bus floe_config floe_sph PRIVATE OpenMP::OpenMP_CXX)
floe_target_defaults(floe_service_kit)
