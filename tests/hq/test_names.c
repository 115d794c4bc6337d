/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Parsing and naming of aircraft Classes, Categories, flight phases, speed ranges. */
#include "check.h"
#include "hqkit/hq.h"

int main(void)
{
  hq_diag d;
  hq_aircraft_class c = HQ_CLASS_I;
  hq_category k = HQ_CAT_A;
  hq_speed_range r = HQ_SPEED_VL;
  int co_ga = -1;

  CHECK(hq_criteria_parse_class("I", &c, &d) == HQ_OK && c == HQ_CLASS_I);
  CHECK(hq_criteria_parse_class("II-L", &c, &d) == HQ_OK && c == HQ_CLASS_II_L);
  CHECK(hq_criteria_parse_class("ii-c", &c, &d) == HQ_OK && c == HQ_CLASS_II_C);
  CHECK(hq_criteria_parse_class(" III ", &c, &d) == HQ_OK && c == HQ_CLASS_III);
  CHECK(hq_criteria_parse_class("IV", &c, &d) == HQ_OK && c == HQ_CLASS_IV);
  /* bad inputs */
  hq_diag_clear(&d);
  CHECK(hq_criteria_parse_class("II", &c, &d) == HQ_EINPUT);
  CHECK(strstr(d.message, "II-L") != NULL && d.status == HQ_EINPUT);
  CHECK(hq_criteria_parse_class("V", &c, &d) == HQ_EINPUT);
  CHECK(hq_criteria_parse_class("", &c, &d) == HQ_EINPUT);
  CHECK(hq_criteria_parse_class("IIII", &c, &d) == HQ_EINPUT);
  CHECK(hq_criteria_parse_class(NULL, &c, &d) == HQ_EINPUT);
  CHECK(hq_criteria_parse_class("III", &c, NULL) == HQ_OK);  /* diag may be NULL */
  CHECK(hq_criteria_parse_class("X", &c, NULL) == HQ_EINPUT);

  CHECK(hq_criteria_parse_category("a", &k, &d) == HQ_OK && k == HQ_CAT_A);
  CHECK(hq_criteria_parse_category("B", &k, &d) == HQ_OK && k == HQ_CAT_B);
  CHECK(hq_criteria_parse_category("C", &k, &d) == HQ_OK && k == HQ_CAT_C);
  CHECK(hq_criteria_parse_category("D", &k, &d) == HQ_EINPUT);
  CHECK(hq_criteria_parse_category("AB", &k, &d) == HQ_EINPUT);
  CHECK(hq_criteria_parse_category("", &k, &d) == HQ_EINPUT);

  /* 8785C 1.4: CO and GA are Category A and select the Table VI CO/GA row. */
  CHECK(hq_criteria_parse_phase("CO", &k, &co_ga, &d) == HQ_OK && k == HQ_CAT_A && co_ga == 1);
  CHECK(hq_criteria_parse_phase("ga", &k, &co_ga, &d) == HQ_OK && k == HQ_CAT_A && co_ga == 1);
  CHECK(hq_criteria_parse_phase("TF", &k, &co_ga, &d) == HQ_OK && k == HQ_CAT_A && co_ga == 0);
  CHECK(hq_criteria_parse_phase("CR", &k, &co_ga, &d) == HQ_OK && k == HQ_CAT_B && co_ga == 0);
  CHECK(hq_criteria_parse_phase("D", &k, &co_ga, &d) == HQ_OK && k == HQ_CAT_B);
  CHECK(hq_criteria_parse_phase("PA", &k, &co_ga, &d) == HQ_OK && k == HQ_CAT_C);
  CHECK(hq_criteria_parse_phase("L", &k, NULL, &d) == HQ_OK && k == HQ_CAT_C);
  CHECK(hq_criteria_parse_phase("XX", &k, &co_ga, &d) == HQ_EINPUT);
  CHECK(hq_criteria_parse_phase("A", &k, &co_ga, &d) == HQ_EINPUT);  /* a category, not a phase */

  CHECK(hq_criteria_parse_speed_range("vl", &r, &d) == HQ_OK && r == HQ_SPEED_VL);
  CHECK(hq_criteria_parse_speed_range("L", &r, &d) == HQ_OK && r == HQ_SPEED_L);
  CHECK(hq_criteria_parse_speed_range("M", &r, &d) == HQ_OK && r == HQ_SPEED_M);
  CHECK(hq_criteria_parse_speed_range("h", &r, &d) == HQ_OK && r == HQ_SPEED_H);
  CHECK(hq_criteria_parse_speed_range("Q", &r, &d) == HQ_EINPUT);

  CHECK_STR(hq_criteria_class_name(HQ_CLASS_II_L), "II-L");
  CHECK_STR(hq_criteria_class_name(HQ_CLASS_II_C), "II-C");
  CHECK_STR(hq_criteria_class_name(HQ_CLASS_IV), "IV");
  CHECK_STR(hq_criteria_class_name((hq_aircraft_class)42), "?");
  CHECK_STR(hq_criteria_category_name(HQ_CAT_B), "B");
  CHECK_STR(hq_criteria_category_name((hq_category)-1), "?");
  CHECK_STR(hq_criteria_speed_range_name(HQ_SPEED_H), "H");
  CHECK_STR(hq_criteria_speed_range_name((hq_speed_range)9), "?");
  CHECK_DONE();
}
