#include <gtest/gtest.h>

#include "hatch/core/error.h"
#include "hatch/core/json.h"

namespace hatch {

TEST(Json, KeepsInsertionOrderAndFormatsNumbersStably) {
  Json j = Json::object();
  j["b"] = 1;
  j["a"] = 0.1;
  j["c"]["nested"] = true;
  j["d"].push("x\"y\n");
  j["d"].push(nullptr);
  EXPECT_EQ(j.dump(), R"({"b": 1, "a": 0.1, "c": {"nested": true}, "d": ["x\"y\n", null]})");
  EXPECT_NE(j.find("c"), nullptr);
  EXPECT_EQ(j.find("zz"), nullptr);
}

TEST(Json, NonFiniteNumbersBecomeNull) {
  Json j = Json::object();
  j["inf"] = 1.0 / 0.0;
  EXPECT_EQ(j.dump(), R"({"inf": null})");
}

TEST(Error, MessageNamesFileAndPlace) {
  EXPECT_EQ(Error(Error::Kind::Input, "m.obj", "bad number", 12).what(), std::string("m.obj:12: bad number"));
  EXPECT_EQ(Error(Error::Kind::Input, "m.ply", "truncated", 0, 640).what(), std::string("m.ply: byte 640: truncated"));
  EXPECT_EQ(Error(Error::Kind::Usage, "", "--view: bad").what(), std::string("--view: bad"));
  EXPECT_EQ(Error(Error::Kind::Input, "m.ply", "x").kind(), Error::Kind::Input);
}

}  // namespace hatch
