# Foxglove WebSocket server (issue 15, protocol foxglove.websocket.v1): the live view of
# `dynobs run --foxglove`. websocketpp on standalone asio and nlohmann-json, all header-only
# Debian packages (libwebsocketpp-dev, libasio-dev, nlohmann-json3-dev); the top-level
# CMakeLists.txt adds this folder only where the three are found (DYNOBS_HAVE_FOXGLOVE).

# websocketpp on standalone asio, for the server and for the test's client.
add_library(dynobs_websocketpp INTERFACE)
target_include_directories(dynobs_websocketpp SYSTEM INTERFACE ${DYNOBS_ASIO_INCLUDE_DIR})
target_link_libraries(dynobs_websocketpp INTERFACE websocketpp::websocketpp Threads::Threads)
target_compile_definitions(dynobs_websocketpp INTERFACE ASIO_STANDALONE
                                                        _WEBSOCKETPP_CPP11_STL_)

add_library(dynobs_foxglove STATIC
  src/dynobs_foxglove/protocol.cpp
  src/dynobs_foxglove/subscriptions.cpp
  src/dynobs_foxglove/ws_server.cpp)
target_include_directories(dynobs_foxglove PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(dynobs_foxglove PUBLIC Threads::Threads
                                      PRIVATE dynobs_websocketpp nlohmann_json::nlohmann_json)
dynobs_target_options(dynobs_foxglove)
