use fixtureless::examples::EXAMPLES;
use fixtureless::planner::{pusher_switches, TrrtStar};
fn main() {
    for ex in EXAMPLES {
        let task = ex.task().unwrap();
        let mut times = vec![];
        let mut sw = vec![];
        let mut ok = 0;
        let mut steps = vec![];
        let mut iters = vec![];
        for seed in 1..=100 {
            let mut s = task.planner.clone();
            s.seed = seed;
            let out = TrrtStar::new(&task, s).solve();
            if out.status.is_solved() {
                ok += 1;
            }
            times.push(out.plan_time_s);
            sw.push(pusher_switches(out.steps.iter().map(|s| s.pusher)));
            steps.push(out.steps.len());
            iters.push(out.iterations);
        }
        times.sort_by(|a, b| a.total_cmp(b));
        let mut sws = sw.clone();
        sws.sort();
        iters.sort();
        println!("{}: ok {ok} median {:.3} ms p90 {:.3} ms, switches median {} hist {:?}, steps {:?} iters med {} max {}",
            ex.file, times[50]*1e3, times[90]*1e3, sws[50],
            (0..5).map(|k| sw.iter().filter(|&&x| x == k).count()).collect::<Vec<_>>(),
            &steps[..10], iters[50], iters[99]);
    }
}
