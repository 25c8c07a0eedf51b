/* GitHub-flavoured Markdown tables for report.md. */
#include "report.h"
#include "report_internal.h"

#include <errno.h>
#include <string.h>

/* '|' and '\' are escaped so they cannot end a cell; line breaks would end the row, so they
 * become spaces. */
static void md_cell(FILE *f, const char *s) {
  fputc(' ', f);
  for (const char *p = s ? s : ""; *p; p++) {
    if (*p == '|' || *p == '\\')
      fputc('\\', f), fputc(*p, f);
    else if (*p == '\n' || *p == '\r')
      fputc(' ', f);
    else
      fputc(*p, f);
  }
  fputs(" |", f);
}

int report_md_table(FILE *f, size_t ncols, const char *const *header, const char *const *cells,
                    size_t nrows, px_err *err) {
  if (!f || !header || ncols == 0 || (!cells && nrows))
    return px_errorf(err, PX_EINPUT, "report_md_table: missing stream, header or cells");
  fputc('|', f);
  for (size_t c = 0; c < ncols; c++)
    md_cell(f, header[c]);
  fputs("\n|", f);
  for (size_t c = 0; c < ncols; c++) {
    int numeric = nrows > 0;
    for (size_t r = 0; r < nrows && numeric; r++)
      numeric = report_is_number(cells[r * ncols + c]);
    fputs(numeric ? " ---: |" : " --- |", f);
  }
  fputc('\n', f);
  for (size_t r = 0; r < nrows; r++) {
    fputc('|', f);
    for (size_t c = 0; c < ncols; c++)
      md_cell(f, cells[r * ncols + c]);
    fputc('\n', f);
  }
  if (fflush(f) != 0 || ferror(f))
    return px_errorf(err, PX_ERUN, "markdown: write failed: %s", px_write_strerror(errno));
  return PX_OK;
}
