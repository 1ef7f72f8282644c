# hid: pen tablets and touch screens through hidraw (hidapi), the generic report-descriptor and
# report parsers, and the hid-recorder raw capture. Links chaserig_acquisition, and chaserig_usb
# to wait for a device that was unplugged.
find_package(PkgConfig REQUIRED)
pkg_check_modules(HIDAPI_HIDRAW REQUIRED IMPORTED_TARGET hidapi-hidraw)
add_library(chaserig_device_hid
  hid_descriptor.cpp
  hid_report.cpp
  hid_recording.cpp
  hid_transport.cpp
  hid_source.cpp
)
target_link_libraries(chaserig_device_hid PUBLIC chaserig_acquisition
  PRIVATE chaserig_usb PkgConfig::HIDAPI_HIDRAW chaserig_warnings)
