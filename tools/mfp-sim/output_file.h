// What every mfp-sim output writer shares: reporting errors, checking that a
// run record fits its scenario, and opening and closing the file so that a
// failed write or close is reported with its reason.
#pragma once

#include <errno.h>
#include <stdio.h>
#include <string.h>

#include <string>

#include "run.h"
#include "scenario.h"

namespace sim {

inline void set_error(std::string *error, const std::string &message) {
  if (error) *error = message;
}

// False, with the frame named, when a frame holds another number of
// characters than the scenario.
inline bool record_matches(const Scenario &s, const RunRecord &r, std::string *error) {
  for (size_t f = 0; f < r.frames.size(); ++f) {
    if (r.frames[f].size() != s.characters.size()) {
      char buf[160];
      snprintf(buf, sizeof buf, "the run record has %zu characters in frame %zu, the scenario %zu", r.frames[f].size(),
               f, s.characters.size());
      set_error(error, buf);
      return false;
    }
  }
  return true;
}

// What every writer checks first: a path was given (else "no <kind> path given") and the
// record fits the scenario.
inline bool can_write(const Scenario &s, const RunRecord &r, const char *path, const char *kind,
                      std::string *error) {
  if (!path) {
    set_error(error, std::string("no ") + kind + " path given");
    return false;
  }
  return record_matches(s, r, error);
}

// Null, with the reason, when path cannot be opened for writing.
inline FILE *open_output(const char *path, std::string *error) {
  FILE *f = fopen(path, "wb");
  if (!f) set_error(error, std::string("cannot write ") + path + ": " + strerror(errno));
  errno = 0;
  return f;
}

// Closes f. True when wrote (the writes' own verdict) and the close succeeded;
// otherwise the reason goes to error.
inline bool close_output(FILE *f, bool wrote, const char *path, std::string *error) {
  int failure = wrote ? 0 : (errno ? errno : EIO);
  if (fclose(f) != 0 && !failure) failure = errno ? errno : EIO;
  if (failure) set_error(error, std::string("cannot write ") + path + ": " + strerror(failure));
  return failure == 0;
}

}  // namespace sim
