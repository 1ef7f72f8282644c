# usb: USB presence for drivers of devices that come and go (libusb: hotplug where the platform
# has it, else polling; debounced), the list of present USB devices, and the udev rule that grants
# access. Not a driver itself; links chaserig_acquisition only.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBUSB REQUIRED IMPORTED_TARGET libusb-1.0)
add_library(chaserig_usb
  presence_debounce.cpp
  usb_presence.cpp
  usb_devices.cpp
  udev_rule.cpp
)
target_link_libraries(chaserig_usb PUBLIC chaserig_acquisition
  PRIVATE PkgConfig::LIBUSB chaserig_warnings)
install(FILES 70-chaserig.rules DESTINATION lib/udev/rules.d)
