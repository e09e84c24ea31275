#pragma once
// The service's HTTP routes: the one table the server registers (server.cpp) and the test
// holds against openapi.json. Paths use OpenAPI templates ("/runs/{id}").

#include <string>
#include <vector>

namespace fc {

enum class RouteId {
  kOpenApi,
  kListProjects,
  kAddProject,
  kGetProject,
  kListRuns,
  kStartRun,
  kGetRun,
  kCancelRun,
  kRunReport,
  kRunFile,
  kListSkills,
  kGetSkill,
  kAddSkill,
  kExportLibrary,
  kGenerate,
};

struct Route {
  RouteId id;
  const char* method;  // "GET", "POST", "DELETE"
  const char* path;
};

inline constexpr Route kRoutes[] = {
    {RouteId::kOpenApi, "GET", "/openapi.json"},
    {RouteId::kListProjects, "GET", "/projects"},
    {RouteId::kAddProject, "POST", "/projects"},
    {RouteId::kGetProject, "GET", "/projects/{id}"},
    {RouteId::kListRuns, "GET", "/runs"},
    {RouteId::kStartRun, "POST", "/runs"},
    {RouteId::kGetRun, "GET", "/runs/{id}"},
    {RouteId::kCancelRun, "DELETE", "/runs/{id}"},
    {RouteId::kRunReport, "GET", "/runs/{id}/report"},
    {RouteId::kRunFile, "GET", "/runs/{id}/files/{name}"},
    {RouteId::kListSkills, "GET", "/library/skills"},
    {RouteId::kGetSkill, "GET", "/library/skills/{name}"},
    {RouteId::kAddSkill, "POST", "/library/skills"},
    {RouteId::kExportLibrary, "GET", "/library/export"},
    {RouteId::kGenerate, "POST", "/generate"},
};

// The OpenAPI document served at /openapi.json (backend/service/openapi.json, embedded at
// build time).
const std::string& OpenApiDocument();

}  // namespace fc
