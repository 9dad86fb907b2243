# Firmware: board code (BSP interface, drivers, application). It does not
# include SystemC; the CPU model in models/cpu implements bsp/bsp.h.
add_library(svp_firmware STATIC
  drivers/xhls_ctrl.cpp drivers/xhls_drivers.cpp drivers/vga_camera.cpp app/stereo_app.cpp)
target_include_directories(svp_firmware PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
