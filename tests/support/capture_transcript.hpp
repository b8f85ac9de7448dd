// The SimSpark captures' transcripts (tests/data/simspark-captures): one message per line,
// "S:" from the server, "C:" from the client, then the payload verbatim; "#" lines are comments.
#pragma once

#include <fstream>
#include <string>
#include <vector>

namespace skillforge::test {

struct TranscriptLine {
  char from;  // 'S' server, 'C' client
  std::string payload;
};

// Empty when the file cannot be read.
inline std::vector<TranscriptLine> readTranscript(const std::string& file) {
  std::ifstream in(file);
  std::vector<TranscriptLine> out;
  for (std::string line; std::getline(in, line);)
    if (line.size() > 2 && (line[0] == 'S' || line[0] == 'C') && line[1] == ':') out.push_back({line[0], line.substr(2)});
  return out;
}

// What the server sent, in order.
inline std::vector<std::string> serverMessages(const std::string& file) {
  std::vector<std::string> out;
  for (TranscriptLine& l : readTranscript(file))
    if (l.from == 'S') out.push_back(std::move(l.payload));
  return out;
}

}  // namespace skillforge::test
