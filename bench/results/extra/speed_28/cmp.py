import json,sys
def load(f):
    rows=[json.loads(l) for l in open(f) if l.strip().startswith('{')]
    return {r['index']:r for r in rows if 'index' in r}
a=load(sys.argv[1]); b=load(sys.argv[2])
ratios=[]; ch=0
for i in sorted(a):
    x=a[i]; y=b[i]
    if x['status']!=y['status']: ch+=1; print('status',i,x['status'],'->',y['status'], x['times_s']['total'], y['times_s']['total'])
    elif x['status']=='ok':
        r=y['eta_s']/x['eta_s']; ratios.append(r)
        if abs(r-1)>0.02: print('eta',i,'%.0f -> %.0f (%.3f)'%(x['eta_s'],y['eta_s'],r), 'time %.2f -> %.2f'%(x['times_s']['total'],y['times_s']['total']), 'trails',x['used_trails'],y['used_trails'])
import statistics as st
if ratios: print('status changes',ch,'eta ratio new/old: n %d median %.4f min %.4f max %.4f'%(len(ratios),st.median(ratios),min(ratios),max(ratios)))
