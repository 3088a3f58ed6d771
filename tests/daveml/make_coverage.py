#!/usr/bin/env python3
"""make_coverage.py - writes coverage.dml: a DAVE-ML model that uses every
element and MathML operator that blockc supports beyond NASA's files, with
check data whose expected values this script computes itself, in plain
Python (math module, hand-written interpolation), independently of blockc.

    python3 tests/daveml/make_coverage.py > tests/daveml/coverage.dml

Tolerance: 1e-9 absolute for every output (the values are O(1)-O(100);
what differs between this evaluation and the generated C is rounding).
"""
import math

SHOTS = [("first", 0.7, -1.3, 0.4), ("second", 1.6, 2.5, 7.0),
         ("third", -0.4, 0.9, -6.0)]

def lin1(bp, v, x, lo_ext, hi_ext):
    if x < bp[0] and not lo_ext: x = bp[0]
    if x > bp[-1] and not hi_ext: x = bp[-1]
    i = 0
    while i < len(bp) - 2 and x >= bp[i + 1]: i += 1
    f = (x - bp[i]) / (bp[i + 1] - bp[i])
    return (1 - f) * v[i] + f * v[i + 1]

def lin2(b1, b2, t, x, y):
    # both clamped (extrapolate neither)
    x = min(max(x, b1[0]), b1[-1]); y = min(max(y, b2[0]), b2[-1])
    i = 0
    while i < len(b1) - 2 and x >= b1[i + 1]: i += 1
    j = 0
    while j < len(b2) - 2 and y >= b2[j + 1]: j += 1
    fx = (x - b1[i]) / (b1[i + 1] - b1[i]); fy = (y - b2[j]) / (b2[j + 1] - b2[j])
    n = len(b2)
    return ((1 - fx) * (1 - fy) * t[i * n + j] + (1 - fx) * fy * t[i * n + j + 1] +
            fx * (1 - fy) * t[(i + 1) * n + j] + fx * fy * t[(i + 1) * n + j + 1])

def floor_(bp, v, x):
    x = min(max(x, bp[0]), bp[-1]); i = 0
    while i < len(bp) - 1 and x >= bp[i + 1]: i += 1
    return v[i]

def nearest(bp, v, x):
    x = min(max(x, bp[0]), bp[-1])
    return v[min(range(len(bp)), key=lambda k: abs(x - bp[k]))]

def lagrange(bp, v, x):
    # with 4 points, the not-a-knot cubic spline is the cubic through them
    s = 0.0
    for i in range(len(bp)):
        p = v[i]
        for j in range(len(bp)):
            if j != i: p *= (x - bp[j]) / (bp[i] - bp[j])
        s += p
    return s

BP3 = [0.0, 1.0, 2.0]
BP4 = [0.0, 1.0, 2.0, 3.0]
T2B1 = [-1.0, 0.0, 1.0]; T2B2 = [0.0, 2.0]
T2 = [1.0, 2.0, 3.0, 5.0, 7.0, 11.0]

def evaluate(x, y, z):
    zl = min(max(z, -5.0), 5.0)            # input z: minValue -5, maxValue 5
    o = {}
    o["a"] = x + y + zl + 1
    o["neg"] = -x
    o["diff"] = x - y
    o["prod"] = 2 * x * y
    o["quot"] = x / y
    o["sq"] = x ** 2
    o["absn"] = abs(-x)
    o["trig"] = math.sin(x) + math.cos(y) + math.tan(zl / 10)
    o["inv"] = math.asin(x / 10) + math.acos(y / 10) + math.atan(zl)
    o["logs"] = (math.exp(x) + math.log(abs(y)) + math.log10(abs(zl)) +
                 math.log(abs(y)) / math.log(2))
    o["roots"] = math.sqrt(abs(x)) + abs(y) ** (1 / 3)
    o["rounding"] = math.floor(x) + math.ceil(y)
    o["minmax"] = min(x, y, zl) + 10 * max(x, y, zl)
    o["angle"] = math.atan2(y, x)
    o["consts"] = math.pi + math.e + 1 + 0
    o["rel"] = ((x < y) + 2 * (y <= x) + 4 * (x > y) + 8 * (x >= x) +
                16 * (x == y) + 32 * (x != y))
    o["logic"] = (((x > 0) and (y < 0)) + 2 * ((x > 0) or (y > 100)) +
                  4 * ((x > 0) != (y > 0)) + 8 * (not (x > 0)))
    o["pw"] = 1.0 if x < 0 else 2.0 if x < 1 else 3.0
    o["limited"] = min(max(2 * x, -1.0), 1.0)
    o["tlin"] = lin1(BP3, [0.0, 10.0, 40.0], 2 * x, True, True)
    o["tlo"] = lin1(BP3, [0.0, 10.0, 40.0], 2 * y, True, False)
    o["t2"] = lin2(T2B1, T2B2, T2, x, y)
    o["tfloor"] = floor_(BP3, [5.0, 6.0, 7.0], x)
    o["tnear"] = nearest(BP3, [5.0, 6.0, 7.0], x)
    o["tspline"] = lagrange(BP4, [1.0, 2.0, 0.0, 5.0], min(max(y, 0.0), 3.0))
    o["tsimple"] = lin1([0.0, 4.0], [1.0, 9.0], min(max(zl, 0.0), 4.0), False, False)
    o["tref"] = lin1(BP3, [3.0, 1.0, 2.0], min(max(y, 0.5), 1.5), False, False)
    o["k"] = 42.0
    return {k: float(v) for k, v in o.items()}

def ci(v): return "<ci>%s</ci>" % v
def cn(v): return "<cn>%s</cn>" % v
def ap(op, *a): return "<apply><%s/>%s</apply>" % (op, "".join(a))

CALCS = [
    ("a", ap("plus", ci("x"), ci("y"), ci("z"), cn("1"))),
    ("neg", ap("minus", ci("x"))),
    ("diff", ap("minus", ci("x"), ci("y"))),
    ("prod", ap("times", cn("2"), ci("x"), ci("y"))),
    ("quot", ap("divide", ci("x"), ci("y"))),
    ("sq", ap("power", ci("x"), cn("2"))),
    ("absn", ap("abs", ap("minus", ci("x")))),
    ("trig", ap("plus", ap("sin", ci("x")), ap("cos", ci("y")),
                ap("tan", ap("divide", ci("z"), cn("10"))))),
    ("inv", ap("plus", ap("arcsin", ap("divide", ci("x"), cn("10"))),
               ap("arccos", ap("divide", ci("y"), cn("10"))), ap("arctan", ci("z")))),
    ("logs", ap("plus", ap("exp", ci("x")), ap("ln", ap("abs", ci("y"))),
                ap("log", ap("abs", ci("z"))),
                "<apply><log/><logbase><cn>2</cn></logbase>%s</apply>" % ap("abs", ci("y")))),
    ("roots", ap("plus", ap("root", ap("abs", ci("x"))),
                 "<apply><root/><degree><cn>3</cn></degree>%s</apply>" % ap("abs", ci("y")))),
    ("rounding", ap("plus", ap("floor", ci("x")), ap("ceiling", ci("y")))),
    ("minmax", ap("plus", ap("min", ci("x"), ci("y"), ci("z")),
                  ap("times", cn("10"), ap("max", ci("x"), ci("y"), ci("z"))))),
    ("angle", '<apply><csymbol definitionURL="http://daveml.org/function_spaces.html#atan2" '
              'encoding="text">atan2</csymbol>%s%s</apply>' % (ci("y"), ci("x"))),
    ("consts", ap("plus", "<pi/>", "<exponentiale/>", "<true/>", "<false/>")),
    ("rel", ap("plus", ap("lt", ci("x"), ci("y")),
               ap("times", cn("2"), ap("leq", ci("y"), ci("x"))),
               ap("times", cn("4"), ap("gt", ci("x"), ci("y"))),
               ap("times", cn("8"), ap("geq", ci("x"), ci("x"))),
               ap("times", cn("16"), ap("eq", ci("x"), ci("y"))),
               ap("times", cn("32"), ap("neq", ci("x"), ci("y"))))),
    ("logic", ap("plus", ap("and", ap("gt", ci("x"), cn("0")), ap("lt", ci("y"), cn("0"))),
                 ap("times", cn("2"), ap("or", ap("gt", ci("x"), cn("0")),
                                         ap("gt", ci("y"), cn("100")))),
                 ap("times", cn("4"), ap("xor", ap("gt", ci("x"), cn("0")),
                                         ap("gt", ci("y"), cn("0")))),
                 ap("times", cn("8"), ap("not", ap("gt", ci("x"), cn("0")))))),
    ("pw", "<apply><piecewise><piece>%s%s</piece><piece>%s%s</piece>"
           "<otherwise>%s</otherwise></piecewise></apply>" %
           (cn("1"), ap("lt", ci("x"), cn("0")), cn("2"), ap("lt", ci("x"), cn("1")), cn("3"))),
    ("limited", ap("times", cn("2"), ci("x"))),
    ("x2", ap("times", cn("2"), ci("x"))),
    ("y2", ap("times", cn("2"), ci("y"))),
]

def main():
    w = print
    w('<?xml version="1.0" standalone="no"?>')
    w('<!DOCTYPE DAVEfunc PUBLIC "-//AIAA//DTD for Flight Dynamic Models - Functions 2.0//EN"')
    w('  "http://www.daveml.org/DTDs/2p0/DAVEfunc.dtd">')
    w('<!-- Written by tests/daveml/make_coverage.py: every DAVE-ML element and')
    w('     MathML operator blockc supports beyond NASA\'s files, with check data')
    w('     computed by that script in plain Python. -->')
    w('<DAVEfunc xmlns="http://daveml.org/2010/DAVEML">')
    w('  <fileHeader name="blockc DAVE-ML coverage model"><creationDate date="2026-12-18"/></fileHeader>')
    w('  <variableDef name="x" varID="x" units="nd"><isInput/></variableDef>')
    w('  <variableDef name="y" varID="y" units="nd"><isInput/></variableDef>')
    w('  <variableDef name="z" varID="z" units="nd" minValue="-5" maxValue="5" initialValue="0">'
      '<isInput/></variableDef>')
    outs = list(evaluate(1, 1, 1).keys())
    for v, m in CALCS:
        extra = ' minValue="-1" maxValue="1"' if v == "limited" else ""
        isout = "<isOutput/>" if v in outs else ""
        w('  <variableDef name="%s" varID="%s" units="nd"%s>%s' % (v, v, extra, isout))
        w('    <calculation><math xmlns="http://www.w3.org/1998/Math/MathML">%s</math></calculation>' % m)
        w('  </variableDef>')
    for v in ["tlin", "tlo", "t2", "tfloor", "tnear", "tspline", "tsimple", "tref"]:
        w('  <variableDef name="%s" varID="%s" units="nd"><isOutput/></variableDef>' % (v, v))
    w('  <variableDef name="k" varID="k" units="nd" initialValue="42"><isOutput/></variableDef>')
    w('  <breakpointDef bpID="BP3"><bpVals>0, 1, 2</bpVals></breakpointDef>')
    w('  <breakpointDef bpID="BP4"><bpVals>0 1 2 3</bpVals></breakpointDef>')
    w('  <breakpointDef bpID="T2B1"><bpVals>-1, 0, 1</bpVals></breakpointDef>')
    w('  <breakpointDef bpID="T2B2"><bpVals>0, 2</bpVals></breakpointDef>')
    w('  <griddedTableDef gtID="REF"><breakpointRefs><bpRef bpID="BP3"/></breakpointRefs>'
      '<dataTable>3, 1, 2</dataTable></griddedTableDef>')
    def fn(dep, ivrs, table):
        w('  <function name="%s_fn">' % dep)
        for ivr in ivrs:
            w('    <independentVarRef %s/>' % ivr)
        w('    <dependentVarRef varID="%s"/>' % dep)
        w('    <functionDefn>%s</functionDefn>' % table)
        w('  </function>')
    def gt(bps, data):
        return ('<griddedTableDef><breakpointRefs>%s</breakpointRefs><dataTable>%s</dataTable>'
                '</griddedTableDef>' % ("".join('<bpRef bpID="%s"/>' % b for b in bps), data))
    fn("tlin", ['varID="x2" extrapolate="both"'], gt(["BP3"], "0, 10, 40"))
    fn("tlo", ['varID="y2" extrapolate="min"'], gt(["BP3"], "0, 10, 40"))
    fn("t2", ['varID="x" min="-1" max="1"', 'varID="y" extrapolate="neither"'],
       gt(["T2B1", "T2B2"], "1, 2, 3, 5, 7, 11"))
    fn("tfloor", ['varID="x" interpolate="floor"'], gt(["BP3"], "5, 6, 7"))
    fn("tnear", ['varID="x" interpolate="discrete"'], gt(["BP3"], "5, 6, 7"))
    fn("tspline", ['varID="y" interpolate="cubicSpline"'], gt(["BP4"], "1, 2, 0, 5"))
    fn("tref", ['varID="y" min="0.5" max="1.5"'], '<griddedTableRef gtID="REF"/>')
    w('  <function name="tsimple_fn">')
    w('    <independentVarPts varID="z">0, 4</independentVarPts>')
    w('    <dependentVarPts varID="tsimple">1, 9</dependentVarPts>')
    w('  </function>')
    w('  <checkData>')
    for name, x, y, z in SHOTS:
        o = evaluate(x, y, z)
        w('    <staticShot name="%s">' % name)
        w('      <checkInputs>')
        for n, v in (("x", x), ("y", y), ("z", z)):
            w('        <signal><signalName>%s</signalName><signalValue>%r</signalValue></signal>' % (n, v))
        w('      </checkInputs>')
        w('      <checkOutputs>')
        for n, v in o.items():
            w('        <signal><signalName>%s</signalName><signalValue>%r</signalValue>'
              '<tol>1e-9</tol></signal>' % (n, v))
        w('      </checkOutputs>')
        w('    </staticShot>')
    w('  </checkData>')
    w('</DAVEfunc>')

main()
