// Decodes a ttsep run with the Java classes lcm-gen made from lcmtypes/*.lcm, as lcm-spy
// would: subscribes to TTSEP_PROGRESS (progress_v2_t) and TTSEP_RESULT (result_v2_t), and when
// the result arrives prints
//   progress=<count> last_best=<energy> result_total=<energy> evaluations=<n> status=<s>
//   scenario=<name> trains=<k> pairs=<k-1> n_s=<n+2> run_starts=<count> run_id_ok=<bool>
//   energies_ok=<bool> result_trains_ok=<bool>
// and exits 0 (exit 2 when nothing arrives within the timeout). energies_ok: every feasible
// progress message's train energies sum to its total, every infeasible one has NaN energies.
//   usage: java -cp lcm.jar:ttsep_lcmtypes.jar:. DecodeRun URL TIMEOUT_S

import java.io.IOException;
import lcm.lcm.LCM;
import lcm.lcm.LCMDataInputStream;
import lcm.lcm.LCMSubscriber;

public class DecodeRun implements LCMSubscriber {
  private int progress = 0;
  private int runStarts = 0;
  private double lastBest = Double.NaN;
  private String runId = null;
  private boolean runIdOk = true;
  private boolean energiesOk = true;
  private ttsep.result_v2_t result = null;

  private static boolean close(double a, double b) {
    return Math.abs(a - b) <= 1e-9 * Math.max(1.0, Math.abs(b));
  }

  public synchronized void messageReceived(LCM lcm, String channel, LCMDataInputStream in) {
    try {
      if (channel.equals("TTSEP_PROGRESS")) {
        ttsep.progress_v2_t p = new ttsep.progress_v2_t(in);
        ++progress;
        if (p.run_start) ++runStarts;
        if (runId == null) runId = p.run_id;
        runIdOk = runIdOk && runId.equals(p.run_id) && p.train_energy.length == p.n_trains;
        double sum = 0.0;
        boolean allNaN = true;
        for (double e : p.train_energy) {
          sum += e;
          allNaN = allNaN && Double.isNaN(e);
        }
        if (p.feasible) energiesOk = energiesOk && close(sum, p.total_energy);
        else energiesOk = energiesOk && allNaN && Double.isNaN(p.total_energy);
        lastBest = p.best_total_energy;
      } else if (channel.equals("TTSEP_RESULT")) {
        result = new ttsep.result_v2_t(in);
        notifyAll();
      }
    } catch (IOException e) {
      System.err.println("undecodable message on " + channel + ": " + e);
      System.exit(3);
    }
  }

  public static void main(String[] args) throws Exception {
    LCM lcm = new LCM(args[0]);
    DecodeRun d = new DecodeRun();
    lcm.subscribe("TTSEP_.*", d);
    System.out.println("ready");
    System.out.flush();
    long deadline = System.currentTimeMillis() + 1000L * Long.parseLong(args[1]);
    synchronized (d) {
      while (d.result == null && System.currentTimeMillis() < deadline) d.wait(100);
      if (d.result == null) {
        System.err.println("no result message within " + args[1] + " s (" + d.progress + " progress)");
        System.exit(2);
      }
      ttsep.result_v2_t r = d.result;
      double sum = 0.0;
      boolean trainsOk = r.trains.length == r.n_trains;
      for (ttsep.train_result_t t : r.trains) {
        sum += t.energy;
        trainsOk = trainsOk && t.n_points > 1 && t.x_m.length == t.n_points && t.v_mps[0] == 0.0;
      }
      trainsOk = trainsOk && close(sum, r.total_energy) && r.run_id.equals(d.runId);
      System.out.println("progress=" + d.progress + " last_best=" + d.lastBest + " result_total="
          + r.total_energy + " evaluations=" + r.evaluations + " status=" + r.status
          + " scenario=" + r.scenario + " trains=" + r.n_trains + " pairs=" + r.n_pairs
          + " n_s=" + r.n_s + " run_starts=" + d.runStarts + " run_id_ok=" + d.runIdOk
          + " energies_ok=" + d.energiesOk + " result_trains_ok=" + trainsOk);
    }
    System.exit(0);
  }
}
