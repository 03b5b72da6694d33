/*
 * main.c - runs every test group of the nagata core; exit status is the
 * number of failed tests (0 when all pass).
 */
#include "tests.h"

int main(void)
{
    int failed = 0;
    failed += run_surface_tests();
    failed += run_patch_tests();
    failed += run_convergence_tests();
    failed += run_project_tests();
    failed += run_hardcase_tests();
    failed += run_contact_tests();
    failed += run_body_tests();
    failed += run_normals_tests();
    return failed;
}
