/* isotune new: a commented starting spec for a new aircraft from its gross
 * weight and blade count (the library's iso_newac_*, docs/new.md). */
#include <errno.h>
#include "cli.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char *gw_text, *config_name, *outp;
static long blades = -1;
static double rpm = -1;
static int compound;
static const char *const configs[] = {"RT", "RET", NULL};

static const cli_opt opts[] = {
    {"--gross-weight", CLI_STRING, &gw_text, 0, 0, 0, NULL, NULL},
    {"--blades", CLI_INT, &blades, 1, 64, 0, NULL, "an integer from 1 to 64"},
    {"--rpm", CLI_DOUBLE, &rpm, 1, 1e5, 0, NULL, "a rotor speed in rpm from 1 to 100000"},
    {"--config", CLI_CHOICE, &config_name, 0, 0, 0, configs, "RT or RET"},
    {"--compound", CLI_FLAG, &compound, 0, 0, 0, NULL, NULL},
    {"--out", CLI_STRING, &outp, 0, 0, 0, NULL, NULL},
};

const cli_command cli_new_cmd = {
    "new", "--gross-weight W --blades N [--rpm RPM] [--config RT|RET] [--compound]\n"
           "             [--out SPEC.yaml]",
    "a commented starting spec for a new aircraft, from the 1968 family's relations against\n"
    "      gross weight (W: \"16800 lbf\", \"7620 kgf\", \"74.7 kN\", or a bare number in lb);\n"
    "      rpm from the family unless --rpm; upper body RT (default: rotor + transmission) or\n"
    "      RET (+ engines); --compound: the 1968 compound family and its 85-100 % rpm range.\n"
    "      Four DAVIs tuned to N/rev at 0.10 in static deflection, with a design section for\n"
    "      optimize (docs/new.md). Writes to stdout, or atomically to --out",
    opts, sizeof opts / sizeof opts[0], 0, 0};

int cmd_new(int argc, char **argv)
{
    int rc = cli_parse(&cli_new_cmd, argc, argv, NULL);
    if (rc) return rc < 0 ? EXIT_OK : rc;
    if (!gw_text) return cli_usage_error(&cli_new_cmd, "--gross-weight is required (e.g. --gross-weight \"16800 lbf\")");
    if (blades < 0) return cli_usage_error(&cli_new_cmd, "--blades is required (an integer from 1 to 64)");
    iso_newac_settings s;
    iso_newac_settings_default(&s);
    char msg[512];
    if (iso_newac_parse_gross_weight(gw_text, &s.gross_weight, msg, sizeof msg) != ISO_OK)
        return cli_usage_error(&cli_new_cmd, "--gross-weight: %s", msg);
    s.blades = (int)blades;
    if (rpm > 0) s.rotor_omega = rpm * ISO_RPM;
    s.config = config_name && !strcmp(config_name, "RET") ? ISO_NEWAC_RET : ISO_NEWAC_RT;
    s.compound = compound;
    if (iso_newac_settings_validate(&s, msg, sizeof msg) != ISO_OK) {
        const char *opt = !strncmp(msg, "gross_weight", 12) ? "--gross-weight"
                          : !strncmp(msg, "rotor", 5)       ? "--rpm"
                          : !strncmp(msg, "blades", 6)      ? "--blades"
                                                            : "settings";
        if (!strcmp(opt, "--gross-weight")) return cli_usage_error(&cli_new_cmd, "%s '%s': %s", opt, gw_text, msg);
        return cli_usage_error(&cli_new_cmd, "%s: %s", opt, msg);
    }
    iso_newac_design d;
    iso_status st = iso_newac_design_make(&s, &d, msg, sizeof msg);
    char *text = NULL;
    size_t len = 0;
    if (st == ISO_OK) st = iso_newac_spec_text(&s, &text, &len, msg, sizeof msg);
    if (st != ISO_OK) {
        fprintf(stderr, "isotune new: %s\n", msg);
        return st == ISO_ERR_NOMEM ? EXIT_OUTPUT : EXIT_USAGE;
    }
    if (d.warning[0]) fprintf(stderr, "isotune new: warning: %s\n", d.warning);
    cli_out out;
    if ((rc = cli_out_open(&out, "new", outp))) {
        free(text);
        return rc;
    }
    int ok = fwrite(text, 1, len, out.f) == len;
    int err = errno;
    free(text);
    /* A failed write is reported with its reason and exit 4, like every
     * other command's (cli_out_commit with ok = 0 would discard silently). */
    errno = err;
    return cli_out_finish(&out, "new", ok ? ISO_OK : ISO_ERR_IO);
}
