#pragma once
// Test helper shared by the service tests: a response body as JSON, a test failure (not a
// crash) when it is not JSON.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "backend/service/http_client.h"

namespace fc::test {

inline nlohmann::json Json(const HttpResponse& r) {
  try {
    return nlohmann::json::parse(r.body);
  } catch (const nlohmann::json::exception& e) {
    ADD_FAILURE() << "not JSON (" << e.what() << "): " << r.body;
    return nlohmann::json::object();
  }
}

}  // namespace fc::test
