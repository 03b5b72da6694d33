/*
 * main.c - runs the test groups of the nagata core; exit status is the
 * number of failed tests (0 when all pass).  NAGATA_TEST_GROUPS, a comma
 * list of group names (surface, patch, convergence, project, hardcases,
 * contact, body, normals), runs those only (tests/mutate uses it).
 */
#include <stdlib.h>
#include <string.h>

#include "tests.h"

static int selected(const char *group)
{
    const char *list = getenv("NAGATA_TEST_GROUPS");
    if (!list || !*list)
    {
        return 1;
    }
    size_t n = strlen(group);
    for (const char *p = list; (p = strstr(p, group)) != NULL; p += n)
    {
        if ((p == list || p[-1] == ',') && (p[n] == ',' || p[n] == '\0'))
        {
            return 1;
        }
    }
    return 0;
}

int main(void)
{
    const struct
    {
        const char *name;
        int (*run)(void);
    } groups[] = {
        {"surface", run_surface_tests}, {"patch", run_patch_tests},
        {"convergence", run_convergence_tests}, {"project", run_project_tests},
        {"hardcases", run_hardcase_tests}, {"contact", run_contact_tests},
        {"body", run_body_tests}, {"normals", run_normals_tests},
    };
    int failed = 0;
    for (size_t g = 0; g < sizeof groups/sizeof groups[0]; ++g)
    {
        if (selected(groups[g].name))
        {
            failed += groups[g].run();
        }
    }
    return failed;
}
