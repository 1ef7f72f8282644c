// USB presence without hardware: the debounce that decides when an unplugged device is back
// (flickers, duplicate and missing hotplug events), and the udev rule ChaseRig prints.
#include <gtest/gtest.h>

#include "acquisition/usb/presence_debounce.hpp"
#include "acquisition/usb/udev_rule.hpp"
#include "acquisition/usb/usb_devices.hpp"

namespace chaserig::acquisition::usb {
namespace {

constexpr TimeNs kMs = 1'000'000;

TEST(PresenceDebounce, AFlickerShorterThanTheSettlingTimeIsNotAReturn) {
  PresenceDebounce d(300 * kMs);
  d.observe(0, false);
  d.observe(100 * kMs, true);
  EXPECT_TRUE(d.settling(200 * kMs));
  d.observe(350 * kMs, false);  // gone again before it settled
  EXPECT_FALSE(d.settled(450 * kMs));
  EXPECT_FALSE(d.settling(450 * kMs));
  d.observe(500 * kMs, true);
  EXPECT_FALSE(d.settled(799 * kMs));
  EXPECT_TRUE(d.settled(800 * kMs));  // counted from 500 ms, not from the flicker at 100 ms
}

TEST(PresenceDebounce, DuplicateAndMissingEventsChangeNothing) {
  PresenceDebounce d(300 * kMs);
  d.observe(0, true);
  d.observe(0, true);  // the same arrival announced twice
  d.observe(50 * kMs, true);
  EXPECT_FALSE(d.settled(299 * kMs));
  // No look for a long time (events lost): presence since the first look still counts.
  EXPECT_TRUE(d.settled(5000 * kMs));
  d.observe(5000 * kMs, true);
  EXPECT_TRUE(d.settled(5000 * kMs));
  d.observe(5100 * kMs, false);  // a departure without any event before the next look
  EXPECT_FALSE(d.settled(5100 * kMs));
}

TEST(UdevRule, NamesTheDeviceByVendorAndProductForBothNodes) {
  const std::string rule = udev_rule_for(0x28bd, 0x095b);
  EXPECT_NE(rule.find("SUBSYSTEM==\"hidraw\", ATTRS{idVendor}==\"28bd\", "
                      "ATTRS{idProduct}==\"095b\", TAG+=\"uaccess\""),
            std::string::npos)
      << rule;
  EXPECT_NE(rule.find("SUBSYSTEM==\"usb\", ATTR{idVendor}==\"28bd\""), std::string::npos);
  EXPECT_NE(rule.find("udevadm control --reload"), std::string::npos);
  EXPECT_EQ(vid_pid_text(0x056a, 0x0383), "056a:0383");
}

TEST(UdevRule, AMissingNodeIsNamedWithoutARule) {
  const std::string why = permission_problem("/dev/hidraw-chaserig-none", 0x056a, 0x0383);
  EXPECT_NE(why.find("/dev/hidraw-chaserig-none: No such file"), std::string::npos) << why;
  EXPECT_EQ(why.find("uaccess"), std::string::npos);
}

}  // namespace
}  // namespace chaserig::acquisition::usb
