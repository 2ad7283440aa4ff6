/* interrupt.h - what an interrupted run (Ctrl-C, kill) leaves: nothing
 * under OUTPUT's name.  The temporary files a run writes are named here;
 * a signal removes them, then the program dies of that signal. */
#ifndef INTERRUPT_H
#define INTERRUPT_H

/* PATH and STAGE (either may be NULL) are removed on SIGINT, SIGTERM or
 * SIGHUP from now on, in place of the files named before. */
void interrupt_remove(const char *path, const char *stage);
/* Nothing is removed any more (the files are in place or gone). */
void interrupt_clear(void);

#endif
