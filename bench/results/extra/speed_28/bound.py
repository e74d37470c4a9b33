import json,sys,statistics as st
def load(f):
    rows=[json.loads(l) for l in open(f) if l.strip().startswith('{')]
    return {r['index']:r for r in rows if 'index' in r}
g=load(sys.argv[1]); e=load(sys.argv[2])
rat=[]; worse=[]
for i in sorted(g):
    a=g[i]; b=e.get(i)
    if b is None: continue
    if a['status']!=b['status']:
        print('status',i,a['status'],b['status'],b.get('error','')[:80]); continue
    if a['status']=='ok' and b['status']=='ok':
        r=a['eta_s']/b['eta_s']; rat.append(r)
        if r>1.01 or r<0.99: worse.append((i,round(r,4),round(a['times_s']['total'],2),round(b['times_s']['total'],2)))
tg=[r['times_s']['total'] for r in g.values()]; te=[r['times_s']['total'] for r in e.values()]
p95=lambda x: sorted(x)[min(len(x)-1,int(round(0.95*(len(x)-1))))]
print('pairs %d both found %d: ETA guided/exact median %.4f p95 %.4f max %.4f min %.4f'%(len(g),len(rat),st.median(rat),p95(rat),max(rat),min(rat)))
print('time guided median %.3f p95 %.3f; exact median %.3f p95 %.3f max %.3f'%(st.median(tg),p95(tg),st.median(te),p95(te),max(te)))
print('off by > 1 %:',worse)
