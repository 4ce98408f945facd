// libFuzzer target: the `geosketch-map/1` and `geosketch-section/1` readers.
//
// Every input must either parse or be rejected with a geosketch::DocumentError;
// any other exception, a sanitizer report or a crash is a finding. A map
// document that parses must survive a round trip through formatMapDocument
// (the formatted text must parse again), otherwise the target aborts.
#include "DocumentError.h"
#include "MapDocumentIO.h"
#include "SectionDocument.h"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> warnings;

  try
  {
    const geosketch::MapDocument doc = geosketch::parseMapDocument(text, "fuzz.json", &warnings);
    const std::string formatted = geosketch::formatMapDocument(doc);
    try
    {
      geosketch::parseMapDocument(formatted, "fuzz-formatted.json", &warnings);
    }
    catch (const geosketch::DocumentError& e)
    {
      std::fprintf(stderr, "formatted map document does not parse again: %s\n--- formatted:\n%s\n",
        e.what(), formatted.c_str());
      std::abort();
    }
  }
  catch (const geosketch::DocumentError&)
  {
    // A rejected document: expected.
  }

  try
  {
    geosketch::parseSectionDocument(text, "fuzz.json", &warnings);
  }
  catch (const geosketch::DocumentError&)
  {
  }
  return 0;
}
