import json,sys,statistics as st
rows=[json.loads(l) for l in open(sys.argv[1]) if l.strip().startswith('{')]
rows=[r for r in rows if 'index' in r]
tot=[r['times_s'].get('total',0) for r in rows]
found=[r for r in rows if r['status']=='ok']
ft=[r['times_s'].get('total',0) for r in found]
def p95(x): x=sorted(x); return x[min(len(x)-1,int(round(0.95*(len(x)-1))))]
print('queries',len(rows),'found',len(found),'statuses',{s:sum(1 for r in rows if r['status']==s) for s in set(r['status'] for r in rows)})
print('all: median %.3f p95 %.3f max %.3f'%(st.median(tot),p95(tot),max(tot)))
print('found: median %.3f p95 %.3f'%(st.median(ft),p95(ft)))
for k in ['direct','legs','hybrid_astar','trail_routing','ground_check','first_try']:
    v=[r['times_s'].get(k,0) for r in rows]
    print(' %s median %.3f p95 %.3f'%(k,st.median(v),p95(v)))
print('prep (first query one-offs): ', {k:round(v,2) for k,v in rows[0]['times_s'].items() if k in ('map_build','clearance_grid','comfort_grid','cost_field','trail_network','ground_clearance_grid','passages')})
