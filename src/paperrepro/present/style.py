"""The stylesheet shared by the report and the comparison page (one place, so neither imports the other)."""

__all__ = ["CSS"]

CSS = """
:root{--ok:#1a7f37;--okbg:#dafbe1;--bad:#b42318;--badbg:#fee4e2;--q:#8a5a00;--qbg:#fff1c2;--ink:#1f2328}
*{box-sizing:border-box}
body{font-family:system-ui,-apple-system,"Segoe UI",Roboto,sans-serif;max-width:1180px;margin:1.5em auto;padding:0 1.2em;
color:var(--ink);line-height:1.5;font-size:15px}
h1{font-size:1.55em;margin-bottom:.2em}h2{border-bottom:2px solid #e5e5e5;padding-bottom:.2em;margin-top:2.2em}
h3{margin-top:1.6em}
a{color:#0b57d0}nav{font-size:.9em;margin:.6em 0 1.2em;display:flex;flex-wrap:wrap;gap:.2em 1em}nav a{white-space:nowrap}
.small{font-size:.85em;color:#57606a}
.badge{display:inline-block;padding:.05em .55em;border-radius:1em;font-size:.8em;font-weight:600;white-space:nowrap}
.reproduced{background:var(--okbg);color:var(--ok)}.not_reproduced{background:var(--badbg);color:var(--bad)}
.not_judged,.not_meaningful,.partly{background:var(--qbg);color:var(--q)}.none{background:#eee;color:#555}.finding-supports{background:#e6f0fa;color:#1a4d80}.finding-refutes{background:#f3e8fa;color:#5a2a80}.reproduces{font-size:1.05em;line-height:1.45}
.cards{display:grid;grid-template-columns:repeat(auto-fit,minmax(250px,1fr));gap:.8em;margin:1em 0}
.card{border:1px solid #e1e4e8;border-radius:8px;padding:.7em .9em;background:#fafbfc}
.card h3{margin:0 0 .3em;font-size:1em}.card .big{font-size:1.5em;font-weight:700}
.card ul{margin:.3em 0 0;padding-left:1.1em;font-size:.9em}
h2.top{margin-top:.6em}
table.top{table-layout:fixed;font-size:.84em}table.top td{white-space:nowrap;overflow:hidden;text-overflow:ellipsis}
table.top col.q{width:36%}table.top col.v{width:12%}table.top col.d{width:11%}table.top col.c{width:29%}
table.top a.q{color:inherit;text-decoration:none}
p.counts{font-size:.85em;color:#57606a;margin:.4em 0}
.div-list{padding-left:1.2em}.div-list li{margin:.45em 0}
.scroll{overflow-x:auto;max-width:100%;margin:.6em 0}
table{border-collapse:collapse;font-size:.86em;width:100%}
th,td{border:1px solid #d8dee4;padding:.3em .5em;vertical-align:top;text-align:left}
th{background:#f3f4f6;font-weight:600}
td.num{font-variant-numeric:tabular-nums;white-space:nowrap}
td.flag-True{background:var(--okbg)}td.flag-False{background:var(--badbg)}
table.claims td.val{width:17%;font-variant-numeric:tabular-nums;word-break:break-word}
table.claims td.verdict{width:9.5em}table.claims td.desc{width:auto}
table.claims details summary{cursor:pointer;color:#57606a;font-size:.92em}
table.claims details p{margin:.3em 0}
details.collapsed>summary{cursor:pointer;font-weight:600;padding:.3em 0}
.erratum{table-layout:fixed;width:100%}.erratum th:first-child{width:8%}.erratum th:last-child{width:15%}
.erratum td{vertical-align:middle}.erratum td.f{overflow-x:auto}
math{font-size:1.08em}.diff{background:#ffe08a;border-radius:2px}
figure{margin:1.2em 0;border-top:1px solid #eee;padding-top:.8em}
.fig{display:grid;grid-template-columns:minmax(0,2fr) minmax(0,1fr);gap:1.1em;align-items:start}
.fig.wide{grid-template-columns:minmax(0,1fr)}
.fig img{max-width:100%;height:auto;border:1px solid #eee;display:block}
.fig aside{font-size:.9em}.fig aside blockquote{margin:.3em 0 .6em;padding:.2em .7em;border-left:3px solid #bbb;
color:#444;font-style:italic}
.fig aside .look{background:#f4f8ff;border-left:3px solid #66f;padding:.3em .6em;margin:.5em 0}
.cmp td.dv{font-weight:600}
pre,code{background:#f6f8fa;border-radius:3px}code{padding:0 .25em}pre{padding:.6em;overflow-x:auto;font-size:.82em;
white-space:pre-wrap;word-break:break-all}
"""
