// For the tests of every component's shipped config file: the values a loaded configuration holds equal the
// defaults of its parameter table, entry by entry (so the file cannot hold another default than the code).
#pragma once

#include <gtest/gtest.h>

#include "rfid_core/ParameterTable.h"

namespace rfid_core_test {

inline void expectValuesAreDefaults(const rfid_core::ParameterTable& loaded, const rfid_core::ParameterTable& defaults) {
  ASSERT_EQ(loaded.entries().size(), defaults.entries().size());
  for (std::size_t i = 0; i < defaults.entries().size(); ++i) {
    EXPECT_EQ(loaded.entries()[i].name, defaults.entries()[i].name);
    EXPECT_EQ(rfid_core::yamlText(loaded.entries()[i].get()), defaults.entries()[i].default_value)
        << defaults.entries()[i].name;
  }
}

}  // namespace rfid_core_test
