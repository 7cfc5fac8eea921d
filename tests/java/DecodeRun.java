// Decodes a ttsep run with the Java classes lcm-gen made from lcmtypes/*.lcm, as lcm-spy
// would: subscribes to TTSEP_PROGRESS and TTSEP_RESULT, and when the result arrives prints
//   progress=<count> last_best=<energy> result_total=<energy> evaluations=<n> status=<s>
// and exits 0 (exit 2 when nothing arrives within the timeout).
//   usage: java -cp lcm.jar:ttsep_lcmtypes.jar:. DecodeRun URL TIMEOUT_S

import java.io.IOException;
import lcm.lcm.LCM;
import lcm.lcm.LCMDataInputStream;
import lcm.lcm.LCMSubscriber;

public class DecodeRun implements LCMSubscriber {
  private int progress = 0;
  private double lastBest = Double.NaN;
  private ttsep.result_t result = null;

  public synchronized void messageReceived(LCM lcm, String channel, LCMDataInputStream in) {
    try {
      if (channel.equals("TTSEP_PROGRESS")) {
        ttsep.progress_t p = new ttsep.progress_t(in);
        ++progress;
        lastBest = p.best_total_energy;
      } else if (channel.equals("TTSEP_RESULT")) {
        result = new ttsep.result_t(in);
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
      System.out.println("progress=" + d.progress + " last_best=" + d.lastBest + " result_total="
          + d.result.total_energy + " evaluations=" + d.result.evaluations + " status="
          + d.result.status);
    }
    System.exit(0);
  }
}
