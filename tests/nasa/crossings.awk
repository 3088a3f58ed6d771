# crossings.awk -v col=NAME TRACE: the upward zero crossings of column NAME
# ("up T", T linear between rows) and its turning points ("peak T V")
BEGIN { FS = "," }
NR == 1 { for (i = 1; i <= NF; i++) if ($i == col) c = i; next }
{
	t = $1; v = $c
	if (NR > 2 && pv < 0 && v >= 0) print "up", pt + (t - pt) * (0 - pv) / (v - pv)
	if (NR > 3 && (pv - ppv) * (v - pv) < 0) print "peak", pt, pv
	ppv = pv; pv = v; pt = t
}
