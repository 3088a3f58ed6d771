/*
 * util.c - the compiler's arena, strings, growable buffers and file output.
 *
 * The compiler runs once per diagram and keeps everything it builds until it
 * exits, so every allocation goes to one arena that xfree_all() releases;
 * passes never free.  Numbers are printed with the shortest "%.Ng" that
 * reads back to the same double, in the C locale (the compiler never calls
 * setlocale), which keeps generated files byte-stable.
 */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <time.h>
#include <unistd.h>

#include "blockc.h"

typedef union {
	long double ld;
	long long ll;
	void *p;
} Align;

typedef struct Chunk {
	struct Chunk *next;
	Align data[];
} Chunk;

static Chunk *chunks;

static void *
raw(size_t n)
{
	Chunk *c = malloc(sizeof(Chunk) + n);
	if (!c) {
		fputs("blockc: out of memory\n", stderr);
		exit(EXIT_INTERNAL);
	}
	c->next = chunks;
	chunks = c;
	return c->data;
}

void *
xalloc(size_t n)
{
	void *p = raw(n ? n : 1);
	memset(p, 0, n ? n : 1);
	return p;
}

void *
xrealloc_arr(void *p, size_t oldn, size_t newn, size_t elem)
{
	void *q = xalloc(newn * elem);
	if (p && oldn)
		memcpy(q, p, oldn * elem);
	return q;
}

char *
xstrndup(const char *s, size_t n)
{
	char *p = xalloc(n + 1);
	memcpy(p, s, n);
	return p;
}

char *
xstrdup(const char *s)
{
	return xstrndup(s, strlen(s));
}

char *
xprintf(const char *fmt, ...)
{
	Buf b = {0};
	va_list ap;
	char *s;

	va_start(ap, fmt);
	buf_vprintf(&b, fmt, ap);
	va_end(ap);
	s = xstrdup(b.s ? b.s : "");
	free(b.s);
	return s;
}

/* strstr(s, needle) for a non-empty needle.  The emitter searches large
 * texts from one match to the next; AddressSanitizer's strstr measures
 * the whole rest of the text at every call, which made those loops
 * quadratic under the sanitizer (a 10^5-block diagram: over 60 s).  This
 * one reads no further than the match. */
char *
str_find(const char *s, const char *needle)
{
	size_t n = strlen(needle);
	for (; (s = strchr(s, needle[0])) != NULL; s++)
		if (strncmp(s, needle, n) == 0)
			return (char *)s;
	return NULL;
}

void
xfree_all(void)
{
	while (chunks) {
		Chunk *c = chunks;
		chunks = c->next;
		free(c);
	}
}

static void
grow(Buf *b, size_t n)
{
	if (b->len + n + 1 <= b->cap)
		return;
	while (b->len + n + 1 > b->cap)
		b->cap = b->cap ? 2 * b->cap : 256;
	b->s = realloc(b->s, b->cap);
	if (!b->s) {
		fputs("blockc: out of memory\n", stderr);
		exit(EXIT_INTERNAL);
	}
}

void
buf_puts(Buf *b, const char *s)
{
	size_t n = strlen(s);
	grow(b, n);
	memcpy(b->s + b->len, s, n + 1);
	b->len += n;
}

/* Two spaces per level. */
void
buf_indent(Buf *b, int depth)
{
	int i;
	for (i = 0; i < depth; i++)
		buf_puts(b, "  ");
}

/* The columns the n bytes of UTF-8 at s take: one per character. */
size_t
utf8_columns(const char *s, size_t n)
{
	size_t i, c = 0;
	for (i = 0; i < n; i++)
		c += ((unsigned char)s[i] & 0xC0) != 0x80;
	return c;
}

void
buf_putc(Buf *b, int c)
{
	grow(b, 1);
	b->s[b->len++] = (char)c;
	b->s[b->len] = 0;
}

void
buf_vprintf(Buf *b, const char *fmt, va_list ap)
{
	va_list aq;
	int n;

	va_copy(aq, ap);
	n = vsnprintf(NULL, 0, fmt, aq);
	va_end(aq);
	if (n < 0)
		ICE("vsnprintf failed");
	grow(b, (size_t)n);
	vsnprintf(b->s + b->len, (size_t)n + 1, fmt, ap);
	b->len += (size_t)n;
}

void
buf_printf(Buf *b, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	buf_vprintf(b, fmt, ap);
	va_end(ap);
}

/* Shortest precision that round-trips v. */
static void
shortest(char *s, size_t n, double v)
{
	int prec;
	double a = fabs(v);
	for (prec = 1; prec < 17; prec++) {
		snprintf(s, n, "%.*g", prec, v);
		if (strtod(s, NULL) == v &&
		    (!strchr(s, 'e') || a < 1e-5 || a >= 1e16))
			return;
	}
	snprintf(s, n, "%.17g", v);
}

void
buf_num(Buf *b, double v)
{
	char s[40];
	if (isnan(v))
		buf_puts(b, "nan");
	else if (isinf(v))
		buf_puts(b, v > 0 ? "inf" : "-inf");
	else {
		shortest(s, sizeof s, v);
		buf_puts(b, s);
	}
}

void
buf_double(Buf *b, double v)
{
	char s[40];
	if (isnan(v)) {
		buf_puts(b, "NAN");
		return;
	}
	if (isinf(v)) {
		buf_puts(b, v > 0 ? "INFINITY" : "(-INFINITY)");
		return;
	}
	if (v == 0 && signbit(v))
		v = 0.0;  /* -0 prints as 0.0: a sign change must not churn diffs */
	shortest(s, sizeof s, v);
	if (!strpbrk(s, ".en"))
		strcat(s, ".0");
	if (v < 0)
		buf_printf(b, "(%s)", s);
	else
		buf_puts(b, s);
}

void
buf_double_signed(Buf *b, double v)
{
	if (v == 0 && signbit(v))
		buf_puts(b, "(-0.0)");
	else
		buf_double(b, v);
}

/* ---- writing files ------------------------------------------------------ */

/* Where one output goes and how. */
typedef struct {
	const char *path;   /* as given */
	char *real;         /* path, or the file its symbolic links end at */
	char *tmp;          /* the temporary beside real, or NULL */
	int inplace;        /* 1: written into real itself (a FIFO, a device,
	                     * a hard-linked file with WF_LINKS_IN_PLACE) */
	int existed;        /* 1: real is a regular file; st is its status */
	struct stat st;
} Out;

/* The files this run reads, which no output may replace. */
static struct {
	dev_t dev;
	ino_t ino;
	const char *what;
} inputs[8];
static int ninputs;

void
protect_input(const char *path, const char *what)
{
	struct stat st;

	if (ninputs < (int)(sizeof inputs / sizeof *inputs) &&
	    stat(path, &st) == 0) {
		inputs[ninputs].dev = st.st_dev;
		inputs[ninputs].ino = st.st_ino;
		inputs[ninputs++].what = what;
	}
}

static int
werror(const char *path, const char *what)
{
	Loc none = {0, 0};
	diag_error(none, "cannot %s '%s': %s", what, path, strerror(errno));
	return 0;
}

/* The file that path's symbolic links lead to, through links to links
 * (path itself when it is not a link), or NULL with errno set. */
static char *
follow(const char *path)
{
	char *p = xstrdup(path), buf[PATH_MAX];
	struct stat st;
	int n;

	for (n = 0; n < 40; n++) {
		const char *slash = strrchr(p, '/');
		ssize_t len;
		if (lstat(p, &st) != 0)
			return NULL;
		if (!S_ISLNK(st.st_mode))
			return p;
		if ((len = readlink(p, buf, sizeof buf - 1)) < 0)
			return NULL;
		buf[len] = 0;
		p = buf[0] == '/' || !slash ? xstrdup(buf)
		    : xprintf("%.*s%s", (int)(slash - p + 1), p, buf);
	}
	errno = ELOOP;
	return NULL;
}

/* Fills o->real and the rest for o->path.  Returns 1, or 0 after
 * reporting an error. */
static int
plan(Out *o, int flags)
{
	Loc none = {0, 0};
	int i;

	o->real = xstrdup(o->path);
	if (lstat(o->path, &o->st) != 0) {
		if (errno == ENOENT)
			return 1;
		return werror(o->path, "write");
	}
	/* a FIFO, device or pipe behind a link (/dev/stdout) is opened
	 * through it; a regular file is replaced where the links end */
	if (S_ISLNK(o->st.st_mode) && (stat(o->path, &o->st) != 0 ||
	    (S_ISREG(o->st.st_mode) && !(o->real = follow(o->path))))) {
		diag_error(none, "cannot write '%s': a symbolic link to a file "
		           "that cannot be reached: %s", o->path, strerror(errno));
		return 0;
	}
	if (S_ISDIR(o->st.st_mode)) {
		diag_error(none, "cannot write '%s': it is a directory", o->path);
		return 0;
	}
	for (i = 0; i < ninputs; i++)
		if (inputs[i].dev == o->st.st_dev && inputs[i].ino == o->st.st_ino) {
			diag_error(none, "cannot write '%s': it is the %s this run "
			           "reads", o->path, inputs[i].what);
			return 0;
		}
	if (!S_ISREG(o->st.st_mode) ||
	    (o->st.st_nlink > 1 && (flags & WF_LINKS_IN_PLACE)))
		o->inplace = 1;
	else
		o->existed = 1;
	return 1;
}

/* Writes all of data to fd, then closes it.  Returns 1, or 0 (errno
 * set). */
static int
put(int fd, const char *data, size_t len)
{
	int e;

	while (len > 0) {
		ssize_t n = write(fd, data, len);
		if (n < 0 && errno == EINTR)
			continue;
		if (n <= 0) {
			e = n < 0 ? errno : EIO;
			close(fd);
			errno = e;
			return 0;
		}
		data += n;
		len -= (size_t)n;
	}
	return close(fd) == 0;
}

/* Six characters of [A-Za-z0-9] that differ between calls and between
 * processes, as mkstemp's are. */
static void
suffix(char s[7])
{
	static const char set[] =
		"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789";
	static unsigned long long x;
	struct timespec ts;
	int i;

	clock_gettime(CLOCK_REALTIME, &ts);
	x ^= (unsigned long long)ts.tv_nsec * 0x9E3779B97F4A7C15ULL ^
	     (unsigned long long)ts.tv_sec ^ (unsigned long long)getpid() << 32;
	if (!x)
		x = 0x9E3779B97F4A7C15ULL;   /* xorshift stays at 0 */
	for (i = 0; i < 6; i++) {
		x ^= x << 13;
		x ^= x >> 7;
		x ^= x << 17;
		s[i] = set[x % (sizeof set - 1)];
	}
	s[6] = 0;
}

/* Creates o's temporary, "<real>.tmp.XXXXXX", exclusively (never
 * through a link or over a file that is there), with the mode a new
 * file gets (0666 less the umask), or, replacing a file, that file's
 * mode and, where allowed, its owner and group; writes data to it.
 * Returns 1, or 0 after reporting an error. */
static int
writetmp(Out *o, const char *data, size_t len)
{
	int fd = -1, tries;
	char sfx[7];

	for (tries = 0; tries < 100 && fd < 0; tries++) {
		suffix(sfx);
		o->tmp = xprintf("%s.tmp.%s", o->real, sfx);
		fd = open(o->tmp, O_WRONLY | O_CREAT | O_EXCL | O_NOCTTY | O_CLOEXEC,
		          0666);
		if (fd < 0 && errno != EEXIST) {
			werror(o->tmp, "create");
			o->tmp = NULL;
			return 0;
		}
	}
	if (fd < 0) {
		werror(o->tmp, "create");
		o->tmp = NULL;
		return 0;
	}
	if (o->existed) {
		mode_t mode = o->st.st_mode & 07777;
		/* the owner where allowed; a set-id bit only with it */
		if (fchown(fd, o->st.st_uid, o->st.st_gid) != 0)
			mode &= ~(mode_t)(S_ISUID | S_ISGID);
		if (fchmod(fd, mode) != 0) {
			werror(o->tmp, "set the mode of");
			close(fd);
			return 0;
		}
	}
	if (!put(fd, data, len))
		return werror(o->tmp, "write");
	return 1;
}

/* Writes data into o->real itself: a FIFO or a device as it is, a
 * regular file truncated first. */
static int
writeinto(const Out *o, const char *data, size_t len)
{
	int fd = open(o->real, O_WRONLY | O_NOCTTY | O_CLOEXEC |
	              (S_ISREG(o->st.st_mode) ? O_TRUNC : 0));

	if (fd < 0 || !put(fd, data, len))
		return werror(o->path, "write");
	return 1;
}

int
write_files(int n, const char *const *paths, const Buf *data, int flags)
{
	Out *o = xalloc((size_t)n * sizeof *o + sizeof *o);
	Loc none = {0, 0};
	int i, ok = 1;

	for (i = 0; i < n; i++) {
		o[i].path = paths[i];
		ok &= plan(&o[i], flags);
	}
	for (i = 0; i < n && ok; i++)
		if (!o[i].inplace)
			ok = writetmp(&o[i], data[i].s ? data[i].s : "", data[i].len);
	/* what cannot be undone once every temporary is ready */
	for (i = 0; i < n && ok; i++)
		if (o[i].inplace)
			ok = writeinto(&o[i], data[i].s ? data[i].s : "", data[i].len);
	for (i = 0; i < n && ok; i++)
		if (o[i].tmp && rename(o[i].tmp, o[i].real) != 0) {
			diag_error(none, "cannot rename '%s' to '%s': %s", o[i].tmp,
			           o[i].real, strerror(errno));
			ok = 0;
		}
	for (i = 0; i < n; i++)
		if (o[i].tmp)
			remove(o[i].tmp);   /* no-op for the renamed ones */
	return ok;
}

int
write_files_atomic(int n, const char *const *paths, const Buf *data)
{
	return write_files(n, paths, data, 0);
}

int
same_file(const char *a, const char *b)
{
	struct stat sa, sb;

	if (stat(a, &sa) != 0 || stat(b, &sb) != 0)
		return 0;
	return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
}

int
make_dirs(const char *path, int dry)
{
	char *p = xstrdup(path), *s = p;
	struct stat st;
	Loc none = {0, 0};

	for (;;) {
		char c;
		while (*s == '/')
			s++;
		while (*s && *s != '/')
			s++;
		c = *s;
		*s = 0;
		if (stat(p, &st) == 0) {
			if (!S_ISDIR(st.st_mode)) {
				diag_error(none, "cannot make output directory '%s': '%s' "
				           "is not a directory", path, p);
				return 0;
			}
		} else if (errno == ENOENT && dry)
			return 1;   /* the rest is made when it is not dry */
		else if (errno != ENOENT || (mkdir(p, 0777) != 0 && errno != EEXIST)) {
			diag_error(none, "cannot make output directory '%s': %s", path,
			           strerror(errno));
			return 0;
		}
		*s = c;
		if (!c)
			return 1;
	}
}

static int stdout_errno;   /* why a flush of stdout failed, or 0 */

int
stdout_flush(void)
{
	if (fflush(stdout) == 0)
		return 1;
	if (!stdout_errno)
		stdout_errno = errno;
	return 0;
}

int
stdout_close(void)
{
	Loc none = {0, 0};

	if (!stdout_flush() || ferror(stdout)) {
		/* a failure that no flush saw: stdio's own, or a printf's */
		diag_error(none, "cannot write standard output: %s",
		           strerror(stdout_errno ? stdout_errno : EIO));
		return 0;
	}
	if (fclose(stdout) != 0 && errno != EBADF) {
		diag_error(none, "cannot write standard output: %s", strerror(errno));
		return 0;
	}
	return 1;
}

unsigned long long
fnv1a(const char *s, size_t n, unsigned long long h)
{
	size_t i;
	for (i = 0; i < n; i++) {
		h ^= (unsigned char)s[i];
		h *= 1099511628211ULL;
	}
	return h;
}

static size_t
hashof(const char *s, size_t n)
{
	return (size_t)fnv1a(s, n, FNV_OFFSET);
}

static void
rehash(Map *m, size_t cap)
{
	const char **keys = xalloc(cap * sizeof *keys);
	int *vals = xalloc(cap * sizeof *vals);
	size_t i, j;

	for (i = 0; i < m->cap; i++) {
		if (!m->keys[i])
			continue;
		j = hashof(m->keys[i], strlen(m->keys[i])) & (cap - 1);
		while (keys[j])
			j = (j + 1) & (cap - 1);
		keys[j] = m->keys[i];
		vals[j] = m->vals[i];
	}
	m->keys = keys;
	m->vals = vals;
	m->cap = cap;
}

void
map_put(Map *m, const char *key, int val)
{
	size_t n = strlen(key), j;

	if (2 * (m->n + 1) > m->cap)
		rehash(m, m->cap ? 2 * m->cap : 64);
	j = hashof(key, n) & (m->cap - 1);
	while (m->keys[j]) {
		if (strcmp(m->keys[j], key) == 0) {
			m->vals[j] = val;
			return;
		}
		j = (j + 1) & (m->cap - 1);
	}
	m->keys[j] = key;
	m->vals[j] = val;
	m->n++;
}

int
map_get(const Map *m, const char *key, size_t len)
{
	size_t j;

	if (!m->cap)
		return -1;
	j = hashof(key, len) & (m->cap - 1);
	while (m->keys[j]) {
		if (strncmp(m->keys[j], key, len) == 0 && m->keys[j][len] == 0)
			return m->vals[j];
		j = (j + 1) & (m->cap - 1);
	}
	return -1;
}
