// Test helper shared by the core query tests (TestPatternScan, TestPieceRuns): a pattern text
// prepared with PreparePattern, failing the calling test when it does not parse.
#ifndef PreparedPatternFor_h
#define PreparedPatternFor_h

#include "PatternScan.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

inline sonicvolume::PreparedPattern Prepare(const std::string& text,
  sonicvolume::MatchMode mode = sonicvolume::MatchMode::Exact, int tolerance = 0, int minRun = 1)
{
  sonicvolume::PatternQuerySettings s;
  s.text = text;
  s.mode = mode;
  s.tolerance = tolerance;
  s.minimumRunLength = minRun;
  sonicvolume::PreparedPattern p;
  std::vector<std::string> warnings;
  std::string error;
  EXPECT_TRUE(sonicvolume::PreparePattern(s, p, warnings, error)) << error;
  return p;
}

#endif
