/* SPDX-License-Identifier: GPL-3.0-or-later */
/* hqkit level: output, units on the command line, usage errors (exit code 1).
 * stdout and stderr are captured into temporary files. */
#define _POSIX_C_SOURCE 200809L
#include "check.h"

#include "cmd_capture.h"

int hq_cmd_level(int argc, char **argv);

/* Run "level" with the given NULL-terminated arguments; returns the exit code. */
static int run(const char *first, ...)
{
  va_list ap;
  va_start(ap, first);
  int rc = capture_run(hq_cmd_level, "level", first, ap);
  va_end(ap);
  return rc;
}

int main(void)
{
  /* The brief's example: Class III Cat C, wn 0.43, zeta 0.2 -> Level 2 (0.10/0.43 = 0.233). */
  CHECK(run("dutch-roll", "--wn", "0.43rad/s", "--zeta", "0.2", "--class", "III", "--category", "C",
            NULL) == 0);
  CHECK(strstr(out, "level:     2\n") != NULL);
  CHECK(strstr(out, "Level 1: zeta_d > 0.232558, wn_d > 0.4 rad/s") != NULL);
  CHECK(strstr(out, "0.1/0.43 = 0.233 > zeta_min 0.08") != NULL);
  CHECK(strstr(out, "source:    MIL-F-8785C 3.3.1.1, Table VI") != NULL);
  CHECK(run("dutch-roll", "--wn=0.43rad/s", "--zeta=0.2", "--class=III", "--category=C", "--json", NULL) == 0);
  {
    static const char head[] = "{\n  \"criterion\": \"dutch-roll\",\n  \"class\": \"III\",\n  \"category\": \"C\",\n"
                               "  \"level\": 2,\n  \"value\": 0.2,\n  \"limits\": [\n    {\n      \"level\": 1,\n"
                               "      \"min\": 0.2325581395,\n      \"max\": null\n    },";
    CHECK(strncmp(out, head, sizeof head - 1) == 0);
  }
  CHECK(strstr(out, "\"rule\": \"Level 1 needs zeta > zeta_req") != NULL);
  CHECK(strstr(out, "\"source\": \"MIL-F-8785C 3.3.1.1, Table VI and notes, p. 22\"\n}\n") != NULL);
  /* units: 24.637 deg/s = 0.43 rad/s; 0.0684366 Hz = 0.43 rad/s */
  CHECK(run("dutch-roll", "--wn", "24.6372deg/s", "--zeta", "0.2", "--class", "III", "--phase", "PA",
            "--json", NULL) == 0);
  CHECK(strstr(out, "\"level\": 2,") != NULL && strstr(out, "\"category\": \"C\"") != NULL);
  CHECK(run("dutch-roll", "--wn", "0.0684366 Hz", "--zeta", "0.2", "--class", "III", "--category", "C",
            NULL) == 0 && strstr(out, "level:     2\n") != NULL);
  /* F-16 (data README): Class IV Cat A Level 2; --phase CO selects the CO/GA row */
  CHECK(run("dutch-roll", "--wn", "3.09239rad/s", "--zeta", "0.1367", "--class", "IV", "--category", "A", NULL) == 0);
  CHECK(strstr(out, "level:     2\n") != NULL);
  CHECK(run("dutch-roll", "--wn", "3.09239rad/s", "--zeta", "0.1367", "--class", "IV", "--phase", "CO", "--json",
            NULL) == 0 && strstr(out, "\"min\": 0.4,") != NULL);
  CHECK(run("dutch-roll", "--wn", "0.35rad/s", "--zeta", "0.5", "--class", "III", "--category", "C",
            "--waive-wn-min", NULL) == 0 && strstr(out, "level:     1\n") != NULL);
  CHECK(run("dutch-roll", "--wn", "0.35rad/s", "--zeta", "0.5", "--class", "III", "--category", "C", NULL) == 0);
  CHECK(strstr(out, "level:     4 (worse than Level 3)\n") != NULL && strstr(out, "note:") != NULL);
  CHECK(run("dutch-roll", "--wn", "2rad/s", "--zeta", "0.2", "--phi-beta", "10", "--class", "IV", "--category",
            "B", NULL) == 0 && strstr(out, "level:     2\n") != NULL);
  /* every criterion through the command */
  CHECK(run("roll-mode", "--tau", "500ms", "--class", "IV", "--category", "A", NULL) == 0);
  CHECK(strstr(out, "tau_R = 0.5 s") != NULL && strstr(out, "level:     1\n") != NULL);
  CHECK(run("roll-mode", "--tau", "1.2s", "--class", "I", "--category", "A", NULL) == 0 &&
        strstr(out, "level:     2\n") != NULL);
  CHECK(run("short-period", "--zeta", "0.3", "--category", "A", "--json", NULL) == 0);
  CHECK(strstr(out, "\"class\": null") != NULL && strstr(out, "\"level\": 2,") != NULL);
  CHECK(run("cap", "--wn", "1.2rad/s", "--n-alpha", "2.7g/rad", "--class", "I", "--category", "C", NULL) == 0 &&
        strstr(out, "level:     1\n") != NULL);
  CHECK(strstr(out, "Level 1: 0.16 <= CAP <= 3.6 1/(g*s^2), wn_sp >= 0.87 rad/s, n/alpha >= 2.7 g/rad") != NULL);
  CHECK(run("cap", "--wn", "1.2rad/s", "--n-alpha", "0.0471239g/deg", "--class", "I", "--category", "C", NULL) == 0 &&
        strstr(out, "level:     1\n") != NULL);  /* 0.0471239 g/deg = 2.7 g/rad */
  CHECK(run("phugoid", "--zeta", "-0.1", "--wn", "0.1rad/s", "--json", NULL) == 0 && strstr(out, "\"level\": 3,") != NULL);
  CHECK(strstr(out, "\"name\": \"T2\",\n      \"unit\": \"s\",\n      \"value\": 69.31471806,") != NULL);
  CHECK(run("phugoid", "--zeta", "0.1", "--wn", "0.1rad/s", "--json", NULL) == 0 &&
        strstr(out, "\"name\": \"T2\",\n      \"unit\": \"s\",\n      \"value\": null,") != NULL);  /* infinite -> null */
  CHECK(run("spiral", "--t2", "0.25min", "--category", "B", NULL) == 0 && strstr(out, "level:     2\n") != NULL);
  CHECK(run("spiral", "--stable", "--category", "A", NULL) == 0 && strstr(out, "level:     1\n") != NULL);
  CHECK(run("roll-spiral", "--zeta-wn", "0.4rad/s", "--category", "C", NULL) == 0 && strstr(out, "level:     2\n") != NULL);
  CHECK(run("roll-spiral", "--zeta-wn", "0.4rad/s", "--category", "A", NULL) == 0 &&
        strstr(out, "not permitted") != NULL && strstr(out, "level:     4") != NULL);
  CHECK(run("roll-performance", "--time", "1.6s", "--speed-range", "M", "--class", "III", "--category", "A",
            NULL) == 0 && strstr(out, "level:     2\n") != NULL);
  CHECK(run("roll-performance", "--time", "1.3s", "--class", "I", "--category", "A", NULL) == 0 &&
        strstr(out, "t_60deg = 1.3 s") != NULL);
  /* help lists every criterion and the unit convention */
  CHECK(run("--help", NULL) == 0);
  const char *names[] = {"short-period", "cap", "phugoid", "roll-mode", "spiral", "roll-spiral",
                         "dutch-roll", "roll-performance", "--phi-beta", "--waive-wn-min", "rad/s, deg/s, 1/s, Hz", "a bare number is a usage error"};
  for (size_t i = 0; i < sizeof names / sizeof names[0]; i++) CHECK(strstr(out, names[i]) != NULL);
  CHECK(run("cap", "-h", NULL) == 0 && strstr(out, "usage: hqkit level") != NULL);

  /* usage errors: exit code 1 and a message naming the problem */
  CHECK(run(NULL) == 1 && strstr(err, "missing CRITERION") != NULL);
  CHECK(run("dutchroll", NULL) == 1 && strstr(err, "unknown criterion") != NULL);
  CHECK(run("dutch-roll", "--wn", "0.43rad/s", "--class", "III", "--category", "C", NULL) == 1 &&
        strstr(err, "--zeta") != NULL);
  CHECK(run("dutch-roll", "--wn", "0.43rad/s", "--zeta", "0.2", "--class", "III", NULL) == 1 &&
        strstr(err, "--category") != NULL);
  CHECK(run("dutch-roll", "--wn", "0.43rad/s", "--zeta", "0.2", "--category", "C", NULL) == 1 &&
        strstr(err, "--class") != NULL);
  CHECK(run("dutch-roll", "--wn", "0.43s", "--zeta", "0.2", "--class", "III", "--category", "C", NULL) == 1 &&
        strstr(err, "--wn 0.43s: expected an angular rate") != NULL);
  /* a dimensional value without its unit: a usage error naming the option and the unit it takes */
  CHECK(run("dutch-roll", "--wn", "0.43", "--zeta", "0.2", "--class", "III", "--category", "C", NULL) == 1 &&
        strstr(err, "--wn 0.43: missing unit") != NULL &&
        strstr(err, "--wn takes a frequency with its unit: rad/s, deg/s, 1/s or Hz, e.g. --wn 0.43rad/s") != NULL);
  CHECK(run("dutch-roll", "--wn=0.43", "--zeta", "0.2", "--class", "III", "--category", "C", NULL) == 1 &&
        strstr(err, "--wn 0.43: missing unit") != NULL);
  CHECK(run("roll-mode", "--tau", "0.5", "--class", "IV", "--category", "A", NULL) == 1 &&
        strstr(err, "--tau takes a time with its unit: s, ms or min") != NULL);
  CHECK(run("spiral", "--t2", "20", "--category", "B", NULL) == 1 && strstr(err, "--t2 20: missing unit") != NULL);
  CHECK(run("roll-performance", "--time", "1.3", "--class", "I", "--category", "A", NULL) == 1 &&
        strstr(err, "--time takes a time") != NULL);
  CHECK(run("roll-spiral", "--zeta-wn", "0.4", "--category", "C", NULL) == 1 &&
        strstr(err, "--zeta-wn takes a frequency") != NULL);
  CHECK(run("cap", "--wn", "1.2rad/s", "--n-alpha", "2.7", "--class", "I", "--category", "C", NULL) == 1 &&
        strstr(err, "--n-alpha takes a load factor per angle with its unit: g/rad or g/deg") != NULL);
  CHECK(run("cap", "--wn", "1.2rad/s", "--n-alpha", "2.7g", "--class", "I", "--category", "C", NULL) == 1);
  /* 1/s is a rate too; Hz is cycles per second */
  CHECK(run("roll-spiral", "--zeta-wn", "0.4 1/s", "--category", "C", NULL) == 0 && strstr(out, "level:     2\n") != NULL);
  CHECK(run("dutch-roll", "--wn", "abc", "--zeta", "0.2", "--class", "III", "--category", "C", NULL) == 1 &&
        strstr(err, "expected a number") != NULL);
  CHECK(run("dutch-roll", "--wn", "nan", "--zeta", "0.2", "--class", "III", "--category", "C", NULL) == 1);
  CHECK(run("dutch-roll", "--wn", "0.43rad/s", "--zeta", "0.2rad", "--class", "III", "--category", "C", NULL) == 1);
  CHECK(run("dutch-roll", "--wn", "-1rad/s", "--zeta", "0.2", "--class", "III", "--category", "C", NULL) == 1 &&
        strstr(err, "wn_d must be a positive") != NULL);
  CHECK(run("dutch-roll", "--wn", "0.43rad/s", "--zeta", "0.2", "--class", "II", "--category", "C", NULL) == 1 &&
        strstr(err, "II-L") != NULL);
  CHECK(run("dutch-roll", "--wn", "0.43rad/s", "--zeta", "0.2", "--class", "III", "--category", "E", NULL) == 1);
  CHECK(run("dutch-roll", "--wn", "0.43rad/s", "--zeta", "0.2", "--class", "III", "--category", "A", "--phase", "PA",
            NULL) == 1 && strstr(err, "disagrees") != NULL);
  CHECK(run("dutch-roll", "--wn", "0.43rad/s", "--zeta", "0.2", "--class", "III", "--category", "C", "--tau", "1s",
            NULL) == 1 && strstr(err, "--tau does not apply to dutch-roll") != NULL);
  CHECK(run("dutch-roll", "--wn", "0.43rad/s", "--wn", "0.5rad/s", "--zeta", "0.2", "--class", "III", "--category", "C",
            NULL) == 1 && strstr(err, "given twice") != NULL);
  CHECK(run("dutch-roll", "--zeta", "0.2", "--class", "III", "--category", "C", "--wn", NULL) == 1 &&
        strstr(err, "needs a value") != NULL);
  CHECK(run("dutch-roll", "--wn", "0.43rad/s", "--zeta", "0.2", "--class", "III", "--category", "C", "--bogus",
            NULL) == 1 && strstr(err, "unknown option") != NULL);
  CHECK(run("dutch-roll", "--wn", "0.43rad/s", "--zeta", "0.2", "--class", "III", "--category", "C", "--co-ga=1",
            NULL) == 1 && strstr(err, "takes no value") != NULL);
  CHECK(run("dutch-roll", "--wn", "0.43rad/s", "--zeta", "0.2", "--class", "IV", "--category", "B", "--co-ga",
            NULL) == 1 && strstr(err, "Category A") != NULL);
  CHECK(run("spiral", "--category", "A", NULL) == 1 && strstr(err, "--t2 or --stable") != NULL);
  CHECK(run("spiral", "--t2", "5s", "--stable", "--category", "A", NULL) == 1);
  CHECK(run("spiral", "--t2", "-5s", "--category", "A", NULL) == 1);
  CHECK(run("roll-mode", "--tau", "0s", "--class", "IV", "--category", "A", NULL) == 1);
  CHECK(run("roll-mode", "--tau", "1rad/s", "--class", "IV", "--category", "A", NULL) == 1);
  CHECK(run("roll-performance", "--time", "2s", "--class", "III", "--category", "A", NULL) == 1 &&
        strstr(err, "--speed-range") != NULL);
  CHECK(run("roll-performance", "--time", "2s", "--speed-range", "VL", "--class", "III", "--category", "A",
            NULL) == 1);
  CHECK(run("roll-performance", "--time", "2s", "--speed-range", "X", "--class", "III", "--category", "A",
            NULL) == 1);
  CHECK(run("roll-performance", "--time", "2s", "--class", "IV", "--category", "A", NULL) == 1 &&
        strstr(err, "not implemented") != NULL);
  CHECK(run("cap", "--wn", "1rad/s", "--n-alpha", "0g/rad", "--class", "I", "--category", "A", NULL) == 1);
  CHECK(run("phugoid", "--zeta", "0.1", "--wn", "0rad/s", NULL) == 1);
  CHECK(run("short-period", "--zeta", "0.3", "--category", "A", "--phase", "XX", NULL) == 1);
  CHECK_DONE();
}
