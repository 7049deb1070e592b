# hamstrip_render: pictures of strips drawn by a real GL (headless OSMesa), PNG through stb.
find_library(OSMESA_LIBRARY OSMesa REQUIRED)
find_path(OSMESA_INCLUDE_DIR GL/osmesa.h REQUIRED)
# libstb-dev ships the headers under include/stb and the compiled implementations in libstb.
find_path(STB_INCLUDE_DIR stb_image_write.h PATH_SUFFIXES stb REQUIRED)
find_library(STB_LIBRARY stb REQUIRED)

file(GLOB HAMSTRIP_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(hamstrip_render STATIC ${HAMSTRIP_RENDER_SOURCES})
target_include_directories(hamstrip_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_include_directories(hamstrip_render SYSTEM PRIVATE ${OSMESA_INCLUDE_DIR} ${STB_INCLUDE_DIR})
target_link_libraries(hamstrip_render PUBLIC hamstrip_io hamstrip::subdiv hamstrip::core
                      PRIVATE ${OSMESA_LIBRARY} ${STB_LIBRARY})
hamstrip_warnings(hamstrip_render)
