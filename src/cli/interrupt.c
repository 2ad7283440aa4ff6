/* interrupt.c - temporaries removed when a run is interrupted. */
#include <signal.h>
#include <stdio.h>
#include <unistd.h>

#include "interrupt.h"

static char temp_path[4096], stage_path[4096];

/* Only async-signal-safe calls here. */
static void on_signal(int sig)
{
	if (temp_path[0])
		unlink(temp_path);
	if (stage_path[0])
		unlink(stage_path);
	signal(sig, SIG_DFL);
	raise(sig);
}

void interrupt_remove(const char *path, const char *stage)
{
	snprintf(temp_path, sizeof temp_path, "%s", path ? path : "");
	snprintf(stage_path, sizeof stage_path, "%s", stage ? stage : "");
	signal(SIGINT, on_signal);
	signal(SIGTERM, on_signal);
	signal(SIGHUP, on_signal);
}

void interrupt_clear(void)
{
	temp_path[0] = stage_path[0] = '\0';
}
